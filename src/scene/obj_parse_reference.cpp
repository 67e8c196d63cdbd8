// parse_obj_reference (scene/obj_parse.hpp): the text checked and rewritten for tinyobjloader,
// then its LoadObj; and the .mtl reader both parsers use.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "scene/input_error.hpp"
#include "scene/model_import.hpp"
#include "scene/obj_parse.hpp"

namespace lambert {

bool huge_exponent(std::string_view w) {
    if (w.empty() || !(std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '+' || w[0] == '-' || w[0] == '.'))
        return false;
    for (std::size_t e = w.find_first_of("eE"); e != std::string_view::npos; e = w.find_first_of("eE", e + 1)) {
        const std::size_t from = e + 1 < w.size() && (w[e + 1] == '+' || w[e + 1] == '-') ? e + 2 : e + 1;
        if (std::min(w.find_first_not_of("0123456789", from), w.size()) - from > 9) return true;
    }
    return false;
}

bool MtlReader::operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                           std::map<std::string, int>* names, std::string* warn, std::string* err) {
    if (name.empty()) return false;  // "mtllib " with nothing after it: no file, as before
    const InputFile* mtl = files_.open_reference_if_present(obj_, name, "mtllib", kMaxMtlBytes);
    if (!mtl) return false;
    if (!parsed_.insert(mtl->id).second) return true;  // its materials are there already
    const std::string& text = *mtl->bytes;
    std::string word;
    uint32_t n = 1;
    for (std::size_t at = 0; at < text.size(); ++n) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        std::istringstream words(text.substr(at, end - at));
        for (bool head = true; words >> word && word[0] != '#'; head = false)
            if (!head && huge_exponent(word))
                throw InputError(mtl->name + ": line " + std::to_string(n) + ": '" + quote_input(word) +
                                 "' has an exponent of more than 9 digits");
        at = end + 1;
    }
    std::istringstream in(text);
    const std::size_t before = materials->size();
    tinyobj::LoadMtl(names, materials, &in, warn, err);
    // The maps of the materials just appended, in their order; a count that disagrees (which the
    // shared segmentation rules out) leaves those materials without maps.
    std::vector<MtlMaps> scanned = scan_mtl_maps(text, *mtl);
    maps_.resize(before);
    if (scanned.size() == materials->size() - before) {
        for (std::size_t i = 0; i < scanned.size(); ++i)
            if (scanned[i].name != (*materials)[before + i].name) scanned[i] = MtlMaps();
        maps_.insert(maps_.end(), scanned.begin(), scanned.end());
    }
    maps_.resize(materials->size());
    return true;
}

namespace {

// An optional sign and decimal digits whose value fits an int.
bool is_int(const std::string& s) {
    const std::size_t sign = s.find_first_not_of("+-") == 1 ? 1 : 0;  // length of one leading sign
    if (s.size() == sign || s.size() - sign > 10 || s.find_first_not_of("0123456789", sign) != std::string::npos)
        return false;
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    return v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
}

// Rewrites the text for tinyobjloader and checks what it would get silently wrong, with the
// line number: line ends become \n (tinyobjloader also ends lines at a lone \r); empty trailing
// face slots ("1//", "1/2/") are dropped, since it reads them as the invalid index 0; `v`/`vn`
// numbers must be finite (it turns "nan" into 0); a face may have at most 255 vertices (it
// counts them in a byte).
ObjFacts prepare_text(std::string_view in, std::string& out, const std::string& file) {
    ObjFacts facts;
    out.clear();
    out.reserve(in.size() + 1);
    std::vector<std::string> words;
    bool faces_since_group = false;
    uint32_t line = 0;
    for (std::size_t at = 0; at < in.size();) {
        ++line;
        std::size_t end = in.find_first_of("\r\n", at);
        if (end == std::string::npos) end = in.size();
        const std::size_t next = in.compare(end, 2, "\r\n") == 0 ? end + 2 : end + 1;
        words.clear();
        for (std::size_t k = at; k < end;) {
            while (k < end && (in[k] == ' ' || in[k] == '\t')) ++k;
            const std::size_t w = k;
            while (k < end && in[k] != ' ' && in[k] != '\t') ++k;
            if (k > w && in[w] == '#') break;  // a comment runs to the end of the line
            if (k > w) words.emplace_back(in, w, k - w);
        }
        const std::string head = words.empty() ? std::string() : words[0];
        const auto where = [&] { return file + ": line " + std::to_string(line) + ": "; };
        for (std::size_t i = 1; i < words.size(); ++i)
            if (huge_exponent(words[i])) throw InputError(where() + "'" + quote_input(words[i]) + "' has an exponent of more than 9 digits");
        if (head == "v" || head == "vn") {
            for (std::size_t i = 1; i < words.size() && i <= 3; ++i) {
                char* stop = nullptr;
                const double x = std::strtod(words[i].c_str(), &stop);
                if (stop == words[i].c_str()) throw InputError(where() + "'" + quote_input(words[i]) + "' is not a number");
                if (!std::isfinite(x) || std::abs(x) > std::numeric_limits<float>::max())
                    throw InputError(where() + "'" + quote_input(words[i]) + "' is not a finite number");
            }
        } else if (head == "s") {
            facts.smoothing_groups = true;
        } else if (head == "o" || head == "g") {
            if (faces_since_group) ++facts.objects;  // tinyobjloader starts a shape here
            faces_since_group = false;
        } else if (head == "l" || head == "p") {
            facts.lines_or_points = true;
        } else if (head == "f") {
            if (words.size() - 1 > 255)
                throw InputError(where() + "a face with " + std::to_string(words.size() - 1) +
                                 " vertices; at most 255 are supported");
            faces_since_group = true;
            out += 'f';
            for (std::size_t i = 1; i < words.size(); ++i) {
                std::string& w = words[i];
                while (!w.empty() && w.back() == '/') w.pop_back();
                // tinyobjloader reads indices with atoi, which turns "99999999999" into -1 (the
                // last vertex) and "2x" into 2: each part must be an integer that fits an int.
                for (std::size_t p = 0; p <= w.size();) {
                    const std::size_t slash = std::min(w.find('/', p), w.size());
                    const std::string part = w.substr(p, slash - p);
                    if (!part.empty() && !is_int(part))
                        throw InputError(where() + "face index '" + quote_input(part) + "' is not an integer in the range of int");
                    p = slash + 1;
                }
                out += ' ';
                out += w;
            }
            out += '\n';
            at = next;
            continue;
        }
        out.append(in, at, end - at);
        out += '\n';
        at = next;
    }
    if (faces_since_group) ++facts.objects;
    return facts;
}

}  // namespace

ObjText parse_obj_reference(std::string_view text, const std::string& file, InputFiles& files,
                            const InputFile& obj, std::size_t max_draws) {
    ObjText out;
    std::string prepared;
    out.facts = prepare_text(text, prepared, file);
    // Refused before tinyobjloader builds a shape per object (10^6 one-face objects would
    // otherwise take gigabytes before any check).
    if (out.facts.objects > max_draws)
        throw InputError(file + ": " + std::to_string(out.facts.objects) + " objects or groups with faces; at most " +
                         std::to_string(max_draws) + " draws are allowed");
    std::string warn, err;
    std::istringstream in(prepared);
    MtlReader mtl(files, obj, out.material_maps);
    if (!tinyobj::LoadObj(&out.attrib, &out.shapes, &out.materials, &warn, &err, &in, &mtl, /*triangulate=*/false,
                          /*default_vcols_fallback=*/false))
        throw InputError(file + ": " + one_line(err, "tinyobjloader reported an unspecified error"));
    out.material_maps.resize(out.materials.size());
    return out;
}

}  // namespace lambert
