// parse_obj_fast (scene/obj_parse.hpp): one pass over the OBJ text that reproduces what
// prepare_text + tinyobjloader's LoadObj (triangulation off) give, for the statements it knows;
// any other line makes it decline. Built with -ffp-contract=off (CMakeLists.txt), so that the
// number arithmetic below is the same sequence of roundings as tinyobjloader's.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <future>
#include <limits>
#include <thread>

#include "io/huge_pages.hpp"
#include "io/optional_thread.hpp"
#include "io/pages_ahead.hpp"
#include "scene/input_error.hpp"
#include "scene/obj_parse.hpp"

namespace lambert {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// tinyobjloader's tryParseDouble, the same operations in the same order (so the same double),
// over one whole word [s, end). False, where the reference might read it otherwise or refuse it,
// unless the word is entirely [sign] (digits [. digits] | . digits) [(e|E) [sign] 1-9 digits].
bool parse_number(const char* s, const char* end, double& out) {
    static constexpr double kPowLut[] = {1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001};
    const char* c = s;
    char sign = '+';
    if (c < end && (*c == '+' || *c == '-')) sign = *c++;
    double mantissa = 0.0;
    int digits = 0;
    while (c < end && is_digit(*c)) {
        mantissa *= 10;
        mantissa += static_cast<int>(*c - 0x30);
        ++c;
        ++digits;
    }
    if (c < end && *c == '.') {
        ++c;
        int read = 1;
        while (c < end && is_digit(*c)) {
            mantissa += static_cast<int>(*c - 0x30) * (read < 8 ? kPowLut[read] : std::pow(10.0, -read));
            ++read;
            ++c;
            ++digits;
        }
    }
    if (digits == 0) return false;
    int exponent = 0;
    if (c < end && (*c == 'e' || *c == 'E')) {
        ++c;
        char exp_sign = '+';
        if (c < end && (*c == '+' || *c == '-')) exp_sign = *c++;
        int read = 0;
        while (c < end && is_digit(*c)) {
            if (++read > 9) return false;
            exponent *= 10;
            exponent += static_cast<int>(*c - 0x30);
            ++c;
        }
        if (read == 0) return false;
        exponent *= (exp_sign == '+' ? 1 : -1);
    }
    if (c != end) return false;
    out = (sign == '+' ? 1 : -1) * (exponent ? std::ldexp(mantissa * std::pow(5.0, exponent), exponent) : mantissa);
    return true;
}

// A face index as tinyobjloader's atoi + fixIndex reads it, where that agrees with prepare_text's
// is_int: an optional sign and 1 to 9 digits, not 0; negative counts back from `n`.
bool parse_index(const char*& c, const char* end, int n, int& out) {
    bool negative = false;
    if (c < end && (*c == '+' || *c == '-')) negative = *c++ == '-';
    int value = 0, read = 0;
    while (c < end && is_digit(*c)) {
        if (++read > 9) return false;
        value = value * 10 + (*c++ - '0');
    }
    if (read == 0 || value == 0) return false;
    out = negative ? n - value : value - 1;
    return true;
}

// The words of a line after its first, up to a word that starts with '#' (prepare_text's rule).
struct Words {
    const char* at;
    const char* end;
    bool next(std::string_view& w) {
        while (at < end && is_space(*at)) ++at;
        if (at == end || *at == '#') return false;
        const char* from = at;
        while (at < end && !is_space(*at)) ++at;
        w = std::string_view(from, std::size_t(at - from));
        return true;
    }
};

bool any_huge_exponent(const char* at, const char* end) {
    Words words{at, end};
    for (std::string_view w; words.next(w);)
        if (huge_exponent(w)) return true;
    return false;
}

// tinyobjloader's SplitString(s, ' ', '\\') for mtllib.
std::vector<std::string> split_mtllib(std::string_view s) {
    std::vector<std::string> out;
    std::string token;
    bool escaping = false;
    for (const char ch : s) {
        if (escaping) {
            escaping = false;
        } else if (ch == '\\') {
            escaping = true;
            continue;
        } else if (ch == ' ') {
            if (!token.empty()) out.push_back(token);
            token.clear();
            continue;
        }
        token += ch;
    }
    out.push_back(token);
    return out;
}

// Upper bounds on what the text holds, from the first characters of each line: so that every
// array is allocated once, at its final size or a little more (io/huge_pages.hpp). Exact where
// every line ends in \n (a line that ends in a lone \r is counted with the next one).
struct Counts {
    std::size_t v = 0, vn = 0, vt = 0, f = 0, f_bytes = 0;
    Counts operator+(const Counts& o) const { return {v + o.v, vn + o.vn, vt + o.vt, f + o.f, f_bytes + o.f_bytes}; }
};

class FastParser {
public:
    FastParser(InputFiles& files, const InputFile& obj, std::size_t max_draws)
        : files_(files), obj_(obj), mtl_(files, obj, out_.material_maps), max_draws_(max_draws) {}
    bool run(std::string_view text, std::size_t split_from);
    ObjText result() { return std::move(out_); }

private:
    bool line(const char* p, const char* e);
    bool lines(const char*& at, const char* end);
    bool vector3(const char* p, const char* e, std::vector<tinyobj::real_t>& to);
    bool face(const char* p, const char* e);
    bool texcoord(const char* p, const char* e);
    void reserve(const Counts& n);
    bool run_split(std::string_view text, std::size_t split);
    bool run_whole(std::string_view text);  // the whole text on this thread
    void append(const FastParser& tail);
    // tinyobjloader's exportGroupsToShape for faces appended to shape_ as they came.
    void export_faces() {
        if (pending_) shape_.name = name_;
        pending_ = false;
    }
    bool new_group();

    InputFiles& files_;
    const InputFile& obj_;
    ObjText out_;  // before mtl_, which writes its material_maps
    MtlReader mtl_;
    std::size_t max_draws_;
    tinyobj::shape_t shape_;
    std::string name_;
    bool pending_ = false;  // faces in shape_ not exported yet (tinyobjloader's prim_group)
    bool faces_since_group_ = false;
    int material_ = -1;
    unsigned smoothing_ = 0;
    int texcoords_ = 0;
    std::map<std::string, int> material_map_;
    std::set<std::string> material_files_;
    // A tail (run_split): the second part of a split text, read on another thread. Its vertex,
    // normal and texcoord numbers continue those of the lines before it (`base`); it reads only
    // the lines whose meaning depends on nothing else (v, vn, vt, f, comments, blank lines) and
    // stops at the first other one (`stop`), where the parser of the first part takes over.
    bool tail_ = false;
    Counts base_;
    const char* stop_ = nullptr;
};

bool FastParser::vector3(const char* p, const char* e, std::vector<tinyobj::real_t>& to) {
    Words words{p, e};
    std::string_view w;
    double v[3];
    for (double& x : v) {
        if (!words.next(w) || !parse_number(w.data(), w.data() + w.size(), x)) return false;
        // prepare_text refuses what is not finite or beyond float's range; its strtod and the
        // arithmetic above might round a value near that bound apart, so the reference decides.
        if (!(std::abs(x) <= 0.5 * double(std::numeric_limits<float>::max()))) return false;
    }
    while (words.at < e && is_space(*words.at)) ++words.at;
    if (words.at != e) return false;  // a fourth word or a comment: vertex colours, or not
    for (const double x : v) to.push_back(static_cast<tinyobj::real_t>(x));
    return true;
}

// tinyobjloader's `vt`: u and v (v is 0 when absent), a third number (w) read and dropped. Declines
// unless the line is 1 to 3 numbers of parse_number's grammar within float's range.
bool FastParser::texcoord(const char* p, const char* e) {
    Words words{p, e};
    std::string_view w;
    double v[3] = {0.0, 0.0, 0.0};
    int n = 0;
    while (words.next(w)) {
        if (n == 3 || !parse_number(w.data(), w.data() + w.size(), v[n])) return false;
        if (!(std::abs(v[n]) <= 0.5 * double(std::numeric_limits<float>::max()))) return false;
        ++n;
    }
    while (words.at < e && is_space(*words.at)) ++words.at;
    if (n == 0 || words.at != e) return false;  // no number, or a comment: the reference decides
    out_.attrib.texcoords.push_back(static_cast<tinyobj::real_t>(v[0]));
    out_.attrib.texcoords.push_back(static_cast<tinyobj::real_t>(v[1]));
    ++texcoords_;
    return true;
}

// A face's corners go straight into the mesh: a line that declines ends the whole parse, so what
// it wrote is never read.
bool FastParser::face(const char* p, const char* e) {
    const int nv = static_cast<int>(base_.v + out_.attrib.vertices.size() / 3);
    const int nn = static_cast<int>(base_.vn + out_.attrib.normals.size() / 3);
    tinyobj::mesh_t& m = shape_.mesh;
    const std::size_t first = m.indices.size();
    Words words{p, e};
    for (std::string_view w; words.next(w);) {
        while (!w.empty() && w.back() == '/') w.remove_suffix(1);  // "1//", "1/2/": prepare_text drops them
        const char* c = w.data();
        const char* end = c + w.size();
        tinyobj::index_t idx{-1, -1, -1};
        if (!parse_index(c, end, nv, idx.vertex_index)) return false;
        if (c < end) {
            if (*c++ != '/') return false;
            if (*c == '/') {  // v//vn
                ++c;
                if (!parse_index(c, end, nn, idx.normal_index)) return false;
            } else {  // v/vt or v/vt/vn
                if (!parse_index(c, end, texcoords_, idx.texcoord_index)) return false;
                if (c < end) {
                    if (*c++ != '/' || !parse_index(c, end, nn, idx.normal_index)) return false;
                }
            }
            if (c != end) return false;
        }
        m.indices.push_back(idx);
    }
    const std::size_t corners = m.indices.size() - first;
    if (corners < 3 || corners > 255) return false;
    m.num_face_vertices.push_back(static_cast<unsigned char>(corners));
    if (!tail_) {  // a tail's faces take the state of the lines before it (append)
        m.material_ids.push_back(material_);
        m.smoothing_group_ids.push_back(smoothing_);
    }
    pending_ = true;
    faces_since_group_ = true;
    return true;
}

// An `o` or `g` line: the faces so far become a shape; prepare_text counts an object.
bool FastParser::new_group() {
    if (faces_since_group_ && ++out_.facts.objects > max_draws_) return false;  // the reference refuses it
    faces_since_group_ = false;
    export_faces();
    if (!shape_.mesh.indices.empty()) {
        if (out_.shapes.empty()) {  // the first shape had the room for all faces: give back the rest
            shape_.mesh.indices.shrink_to_fit();
            shape_.mesh.num_face_vertices.shrink_to_fit();
            shape_.mesh.material_ids.shrink_to_fit();
            shape_.mesh.smoothing_group_ids.shrink_to_fit();
        }
        out_.shapes.push_back(std::move(shape_));
    }
    shape_ = tinyobj::shape_t();
    return true;
}

bool FastParser::line(const char* p, const char* e) {
    while (p < e && is_space(*p)) ++p;
    if (p == e || *p == '#') return true;
    const char* head_end = p;
    while (head_end < e && !is_space(*head_end)) ++head_end;
    const std::string_view head(p, std::size_t(head_end - p));
    const bool spaced = head_end < e;  // tinyobjloader wants a space or tab after the keyword
    if (head == "v") return spaced && vector3(head_end, e, out_.attrib.vertices);
    if (head == "f") return spaced && face(head_end, e);
    if (head == "vn") return spaced && vector3(head_end, e, out_.attrib.normals);
    if (head == "vt") return spaced && texcoord(head_end, e);
    if (tail_) {  // the parser of the first part reads this line and the rest
        stop_ = p;
        return false;
    }
    if (head == "s") {
        out_.facts.smoothing_groups = true;
        Words words{head_end, e};
        std::string_view w, more;
        if (!words.next(w) || words.next(more)) return false;
        if (w == "off") {
            smoothing_ = 0;
            return true;
        }
        if (w.size() > 9) return false;
        unsigned id = 0;
        for (const char c : w) {
            if (!is_digit(c)) return false;
            id = id * 10 + unsigned(c - '0');
        }
        smoothing_ = id;
        return true;
    }
    if (any_huge_exponent(head_end, e)) return false;
    if (head == "o") {
        if (!spaced || !new_group()) return false;
        name_.assign(p + 2, e);  // the rest of the line as it is, as tinyobjloader takes it
        return true;
    }
    if (head == "g") {
        if (!spaced || !new_group()) return false;
        name_.clear();  // every word after "g" (comments too), joined by single spaces
        for (const char* c = head_end; c < e;) {
            while (c < e && is_space(*c)) ++c;
            const char* from = c;
            while (c < e && !is_space(*c)) ++c;
            if (c == from) break;
            if (!name_.empty()) name_ += ' ';
            name_.append(from, c);
        }
        return true;
    }
    if (head == "usemtl") {
        const char* c = head_end;
        while (c < e && is_space(*c)) ++c;
        const char* from = c;
        while (c < e && !is_space(*c)) ++c;
        const auto it = material_map_.find(std::string(from, c));
        const int id = it != material_map_.end() ? it->second : -1;
        if (id != material_) {
            export_faces();
            material_ = id;
        }
        return true;
    }
    if (head == "mtllib") {
        if (!spaced) return false;
        std::string warn, err;
        for (const std::string& f : split_mtllib(std::string_view(p + 7, std::size_t(e - p - 7)))) {
            if (material_files_.count(f) > 0) continue;
            if (mtl_(f, &out_.materials, &material_map_, &warn, &err)) {
                material_files_.insert(f);
                break;
            }
        }
        return true;
    }
    return false;  // l, p and everything else: the reference
}

Counts count_lines(std::string_view text) {
    Counts n;
    const char* at = text.data();
    const char* const end = at + text.size();
    while (at < end) {
        const char* e = static_cast<const char*>(std::memchr(at, '\n', std::size_t(end - at)));
        if (!e) e = end;
        const char* p = at;
        while (p < e && is_space(*p)) ++p;
        if (e - p >= 2) {
            if (p[0] == 'v' && is_space(p[1])) ++n.v;
            else if (p[0] == 'v' && p[1] == 'n') ++n.vn;
            else if (p[0] == 'v' && p[1] == 't') ++n.vt;
            else if (p[0] == 'f' && is_space(p[1])) {
                ++n.f;
                n.f_bytes += std::size_t(e - p);
            }
        }
        at = e + 1;
    }
    return n;
}

void FastParser::reserve(const Counts& n) {
    reserve_huge(out_.attrib.vertices, 3 * n.v);
    reserve_huge(out_.attrib.normals, 3 * n.vn);
    reserve_huge(out_.attrib.texcoords, 2 * n.vt);
    reserve_huge(shape_.mesh.indices, n.f_bytes / 2);  // a corner takes at least 2 bytes ("f 1 2 3")
    reserve_huge(shape_.mesh.num_face_vertices, n.f);
    if (tail_) return;
    reserve_huge(shape_.mesh.material_ids, n.f);
    reserve_huge(shape_.mesh.smoothing_group_ids, n.f);
}

// The lines of [at, end); `at` is left at the line that declined or stopped a tail.
bool FastParser::lines(const char*& at, const char* end) {
    while (at < end) {
        const char* e = at;
        while (e < end && *e != '\n' && *e != '\r') ++e;
        if (!line(at, e)) return false;
        at = e < end && *e == '\r' && e + 1 < end && e[1] == '\n' ? e + 2 : e + 1;
    }
    return true;
}

// The tail's vertices and faces appended as if its lines had been read here.
void FastParser::append(const FastParser& tail) {
    tinyobj::attrib_t& a = out_.attrib;
    const tinyobj::attrib_t& b = tail.out_.attrib;
    a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    a.texcoords.insert(a.texcoords.end(), b.texcoords.begin(), b.texcoords.end());
    texcoords_ += static_cast<int>(b.texcoords.size() / 2);
    const tinyobj::mesh_t& t = tail.shape_.mesh;
    const std::size_t faces = t.num_face_vertices.size();
    if (faces == 0) return;
    tinyobj::mesh_t& m = shape_.mesh;
    m.indices.insert(m.indices.end(), t.indices.begin(), t.indices.end());
    m.num_face_vertices.insert(m.num_face_vertices.end(), t.num_face_vertices.begin(), t.num_face_vertices.end());
    m.material_ids.insert(m.material_ids.end(), faces, material_);
    m.smoothing_group_ids.insert(m.smoothing_group_ids.end(), faces, smoothing_);
    pending_ = true;
    faces_since_group_ = true;
}

// [0, split) here and [split, end) on a second thread as a tail, each counted by its own thread
// first; then the tail appended and the lines from where it stopped read here. The tail's numbers
// assume that the first part has as many v, vn and vt lines as count_lines found: where it has
// not (a line ending in a lone \r), the tail is dropped and its lines are read here.
bool FastParser::run_split(std::string_view text, std::size_t split) {
    FastParser tail(files_, obj_, max_draws_);
    tail.tail_ = true;
    std::promise<Counts> head_counts, tail_counts;
    std::future<Counts> head_future = head_counts.get_future(), tail_future = tail_counts.get_future();
    bool tail_ok = false;
    std::exception_ptr tail_error;
    const char* const end = text.data() + text.size();
    const char* tail_at = text.data() + split;
    auto read_tail = [&] {
        // Neither thread can throw before it has given the other its counts: no wait is endless.
        const Counts own = count_lines(text.substr(split));
        tail_counts.set_value(own);
        try {
            const Counts base = head_future.get();
            tail.base_ = base;
            tail.texcoords_ = static_cast<int>(base.vt);
            tail.reserve(own);
            tail_ok = tail.lines(tail_at, end) || tail.stop_;
        } catch (...) {
            tail_error = std::current_exception();
        }
    };
    std::jthread worker = thread_if_possible(read_tail);
    if (!worker.joinable()) return run_whole(text);  // no second thread: the one-thread parse
    const Counts head = count_lines(text.substr(0, split));
    head_counts.set_value(head);
    const Counts all = head + tail_future.get();
    reserve(all);
    // What the whole text puts into these arrays for certain if it is read (a face has 3 corners
    // at least), within what was reserved, cleared on another core from the end, where the
    // tail's part is appended first.
    const auto first = [](const auto& v, std::size_t n) {
        return PagesAhead::Range{v.data(), std::min(n, v.capacity()) * sizeof(v[0])};
    };
    const tinyobj::mesh_t& m = shape_.mesh;
    const PagesAhead ahead({first(out_.attrib.vertices, 3 * all.v), first(out_.attrib.normals, 3 * all.vn),
                            first(out_.attrib.texcoords, 2 * all.vt), first(m.indices, 3 * all.f),
                            first(m.num_face_vertices, all.f), first(m.material_ids, all.f),
                            first(m.smoothing_group_ids, all.f)});
    const char* at = text.data();
    const bool head_ok = lines(at, text.data() + split);
    worker.join();
    if (tail_error) std::rethrow_exception(tail_error);
    if (!head_ok) return false;
    if (out_.attrib.vertices.size() != 3 * head.v || out_.attrib.normals.size() != 3 * head.vn ||
        out_.attrib.texcoords.size() != 2 * head.vt)
        return lines(at, end);  // the counts were off: the tail's numbers are wrong
    if (!tail_ok) return false;  // it declined a line, as this parser would have
    append(tail);
    at = tail.stop_ ? tail.stop_ : end;
    return lines(at, end);
}

bool FastParser::run_whole(std::string_view text) {
    // Lines that end in a lone \r are counted as one here: the bounds are then too small, which
    // only costs a reallocation.
    reserve(count_lines(text));
    const char* at = text.data();
    return lines(at, text.data() + text.size());
}

bool FastParser::run(std::string_view text, std::size_t split_from) {
    const char* nl = split_from < text.size()
                         ? static_cast<const char*>(std::memchr(text.data() + split_from, '\n', text.size() - split_from))
                         : nullptr;
    if (nl && nl + 1 < text.data() + text.size()) {
        if (!run_split(text, std::size_t(nl + 1 - text.data()))) return false;
    } else if (!run_whole(text)) {
        return false;
    }
    if (faces_since_group_ && ++out_.facts.objects > max_draws_) return false;
    export_faces();
    if (!shape_.mesh.indices.empty()) out_.shapes.push_back(std::move(shape_));
    out_.material_maps.resize(out_.materials.size());
    return true;
}

}  // namespace

std::optional<ObjText> parse_obj_fast(std::string_view text, InputFiles& files, const InputFile& obj,
                                      std::size_t max_draws) {
    return parse_obj_fast(text, files, obj, max_draws, text.size() >= kObjSplitBytes ? text.size() / 2 : text.size());
}

std::optional<ObjText> parse_obj_fast(std::string_view text, InputFiles& files, const InputFile& obj,
                                      std::size_t max_draws, std::size_t split_from) {
    FastParser parser(files, obj, max_draws);
    try {
        if (!parser.run(text, split_from)) return std::nullopt;
    } catch (const InputError&) {
        return std::nullopt;  // an mtllib the reader refused: the reference reports what comes first
    }
    return parser.result();
}

}  // namespace lambert
