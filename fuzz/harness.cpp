#include "harness.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "math/model_stack.hpp"
#include "scene/input_error.hpp"
#include "scene/model_import.hpp"
#include "scene/limits.hpp"
#include "scene/obj_parse.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_source.hpp"

#ifndef LAMBERT_SOURCE_DIR
#error "LAMBERT_SOURCE_DIR must name the source tree (for the sidecar files)"
#endif

namespace lambert::fuzz {
namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& path, const uint8_t* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) throw std::runtime_error("fuzz harness: cannot write " + path.string());
}

// Copies the regular files under `dir` whose extension is in `exts` (all when empty) into `to`.
void copy_flat(const fs::path& dir, const fs::path& to, std::initializer_list<std::string_view> exts) {
    std::error_code ec;
    const fs::recursive_directory_iterator end;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file()) continue;
        const std::string ext = it->path().extension().string();
        bool wanted = exts.size() == 0;
        for (std::string_view e : exts) wanted = wanted || ext == e;
        if (wanted) fs::copy_file(it->path(), to / it->path().filename(), fs::copy_options::skip_existing, ec);
    }
}

void remove_work_dir() {
    std::error_code ec;
    fs::remove_all(work_dir(), ec);
}

}  // namespace

Format format_from_name(const std::string& name) {
    if (name == "scene") return Format::Scene;
    if (name == "obj") return Format::Obj;
    if (name == "gltf") return Format::Gltf;
    throw std::invalid_argument("unknown fuzz format '" + name + "' (scene, obj or gltf)");
}

const fs::path& work_dir() {
    static const fs::path dir = [] {
        std::error_code ec;
        const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        std::string templ = (base / "lambert-fuzz-XXXXXX").string();
        if (!::mkdtemp(templ.data())) throw std::runtime_error("fuzz harness: mkdtemp failed in " + base.string());
        const fs::path d(templ);
        const fs::path src(LAMBERT_SOURCE_DIR);
        copy_flat(src / "assets" / "models", d, {});
        copy_flat(src / "tests" / "data" / "bad", d, {".bin", ".mtl"});
        return d;
    }();
    static const bool cleanup_registered = (std::atexit(&remove_work_dir), true);
    (void)cleanup_registered;
    return dir;
}

namespace {

// The fast OBJ parser must agree with the reference wherever it answers (scene/obj_parse.hpp),
// and its two-thread form, split in the middle or at a quarter, with its one-thread form: a
// disagreement, or a fast answer for a text the reference refuses, aborts (a finding).
void check_obj_parsers(const fs::path& file) {
    InputFiles fast_files, reference_files;
    const InputFile& a = fast_files.open(file, kMaxObjBytes);
    std::string_view text = *a.bytes;
    if (text.find('\0') != std::string_view::npos) return;  // import_obj refuses these before parsing
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    const std::optional<ObjText> fast = parse_obj_fast(text, fast_files, a, SceneLimits::kDefaultMaxDraws, text.size());
    for (const std::size_t at : {text.size() / 2, text.size() / 4}) {
        InputFiles split_files;
        const std::optional<ObjText> split =
            parse_obj_fast(text, split_files, split_files.open(file, kMaxObjBytes), SceneLimits::kDefaultMaxDraws, at);
        const std::string difference = split.has_value() != fast.has_value() ? "one answers, the other declines"
                                       : fast ? obj_text_difference(*fast, *split) : "";
        if (!difference.empty()) {
            std::fprintf(stderr, "fuzz_obj: the OBJ parser split at byte %zu differs from the unsplit one: %s\n", at,
                         difference.c_str());
            std::abort();
        }
    }
    if (!fast) return;
    const InputFile& b = reference_files.open(file, kMaxObjBytes);
    std::string difference;
    try {
        difference = obj_text_difference(*fast, parse_obj_reference(text, b.name, reference_files, b, SceneLimits::kDefaultMaxDraws));
    } catch (const InputError& e) {
        difference = std::string("the reference refuses it: ") + e.what();
    }
    if (!difference.empty()) {
        std::fprintf(stderr, "fuzz_obj: the fast OBJ parser differs from the reference: %s\n", difference.c_str());
        std::abort();
    }
}

}  // namespace

bool load_input(Format format, const uint8_t* data, std::size_t size, std::string* refusal) {
    const fs::path& dir = work_dir();
    try {
        switch (format) {
            case Format::Scene: {
                const fs::path file = dir / "in.json";
                write_file(file, data, size);
                (void)load_scene(file.string(), SceneFileOptions{});  // load, then validate, as the CLI does
                return true;
            }
            case Format::Obj: {
                const std::string_view text(reinterpret_cast<const char*>(data), size);
                constexpr std::string_view kMarker = "\n#@mtl\n";
                const std::size_t at = text.find(kMarker);
                const std::size_t obj_size = at == std::string_view::npos ? size : at + 1;
                write_file(dir / "in.obj", data, obj_size);
                if (at != std::string_view::npos)
                    write_file(dir / "fuzz.mtl", data + at + kMarker.size(), size - at - kMarker.size());
                check_obj_parsers(dir / "in.obj");
                (void)load_scene((dir / "in.obj").string(), SceneFileOptions{});
                return true;
            }
            case Format::Gltf: {
                const fs::path file = dir / "in.gltf";
                write_file(file, data, size);
                (void)load_scene(file.string(), SceneFileOptions{});
                return true;
            }
        }
    } catch (const InputError& e) {
        if (refusal) *refusal = e.what();
        return false;
    }
    return false;
}

}  // namespace lambert::fuzz
