#include "scene/mtl_maps.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "scene/input_error.hpp"
#include "scene/input_files.hpp"

namespace lambert {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

// The words of a map statement after its keyword, with where each starts (the name is the rest
// of the line from its first word).
struct Cursor {
    std::string_view s;
    std::size_t at = 0;
    std::string_view peek() {
        while (at < s.size() && is_space(s[at])) ++at;
        std::size_t e = at;
        while (e < s.size() && !is_space(s[e])) ++e;
        return s.substr(at, e - at);
    }
    void skip(std::string_view w) { at += w.size(); }
};

bool finite_number(std::string_view w, double& out) {
    if (w.empty()) return false;
    const std::string text(w);
    char* stop = nullptr;
    out = std::strtod(text.c_str(), &stop);
    return stop == text.c_str() + text.size() && std::isfinite(out);
}

// Up to `most` numbers (at least `least`) into out[]; false when fewer than `least` follow.
bool numbers(Cursor& c, int least, int most, double* out) {
    int read = 0;
    for (double x; read < most && finite_number(c.peek(), x); ++read) {
        if (out) out[read] = x;
        c.skip(c.peek());
    }
    return read >= least;
}

bool on_off(Cursor& c, bool& out) {
    const std::string_view w = c.peek();
    if (w != "on" && w != "off") return false;
    out = w == "on";
    c.skip(w);
    return true;
}

MtlMap parse_map(std::string_view rest, std::string_view key, uint32_t line, const std::string& file) {
    MtlMap m;
    m.line = line;
    const std::string where = file + ": line " + std::to_string(line) + ": " + std::string(key) + ": ";
    Cursor c{rest};
    for (;;) {
        const std::string_view w = c.peek();
        if (w.empty()) break;
        if (w == "-o" || w == "-s") {
            c.skip(w);
            double v[3] = {w == "-s" ? 1.0 : 0.0, w == "-s" ? 1.0 : 0.0, 0.0};
            if (!numbers(c, 1, 3, v)) {
                m.notes.push_back(where + "option " + std::string(w) + " needs 1 to 3 finite numbers; left out");
                continue;
            }
            double* to = w == "-o" ? m.offset : m.scale;
            to[0] = v[0];
            to[1] = v[1];
        } else if (w == "-clamp") {
            c.skip(w);
            if (!on_off(c, m.clamp)) m.notes.push_back(where + "option -clamp needs on or off; left out");
        } else if (w == "-blendu" || w == "-blendv" || w == "-cc") {
            c.skip(w);
            bool ignored = false;
            const bool ok = on_off(c, ignored);
            m.notes.push_back(where + "option " + std::string(w) + " is not supported" + (ok ? "" : " (and needs on or off)") +
                              "; left out");
        } else if (w == "-bm" || w == "-boost" || w == "-texres" || w == "-mm" || w == "-t") {
            c.skip(w);
            const int most = w == "-t" ? 3 : w == "-mm" ? 2 : 1;
            numbers(c, 0, most, nullptr);
            m.notes.push_back(where + "option " + std::string(w) + " is not supported; left out");
        } else if (w == "-imfchan" || w == "-type" || w == "-colorspace") {
            c.skip(w);
            c.skip(c.peek());
            m.notes.push_back(where + "option " + std::string(w) + " is not supported; left out");
        } else {
            m.file = std::string(c.s.substr(c.at));  // the rest of the line: trailing blanks were trimmed
            break;
        }
    }
    if (m.file.empty()) m.notes.push_back(where + "names no image file; left out");
    return m;
}

}  // namespace

std::vector<MtlMaps> scan_mtl_maps(std::string_view text, const InputFile& mtl) {
    std::vector<MtlMaps> out;
    MtlMaps cur;
    cur.mtl = &mtl;
    cur.mtl_name = mtl.name;
    uint32_t line = 0;
    for (std::size_t at = 0; at < text.size();) {
        ++line;
        std::size_t end = text.find_first_of("\r\n", at);
        if (end == std::string_view::npos) end = text.size();
        std::size_t next = end + 1;
        if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') next = end + 2;
        std::string_view l = text.substr(at, end - at);
        at = next;
        while (!l.empty() && is_space(l.back())) l.remove_suffix(1);
        while (!l.empty() && is_space(l.front())) l.remove_prefix(1);
        if (l.empty() || l[0] == '#') continue;
        const auto keyword = [&](std::string_view k) { return l.size() > k.size() && l.substr(0, k.size()) == k && is_space(l[k.size()]); };
        if (keyword("newmtl")) {
            if (!cur.name.empty()) out.push_back(std::move(cur));
            cur = MtlMaps();
            cur.mtl = &mtl;
            cur.mtl_name = mtl.name;
            cur.name = std::string(l.substr(7));
            continue;
        }
        if (keyword("Kd")) cur.has_kd = true;
        static constexpr const char* kKeys[4] = {"map_Ka", "map_Kd", "map_Ks", "map_Ke"};
        std::optional<MtlMap>* slots[4] = {&cur.ka, &cur.kd, &cur.ks, &cur.ke};
        for (int k = 0; k < 4; ++k)
            if (keyword(kKeys[k])) *slots[k] = parse_map(l.substr(7), kKeys[k], line, mtl.name);
    }
    out.push_back(std::move(cur));
    return out;
}

}  // namespace lambert
