// The texture map statements of a .mtl file (map_Ka, map_Kd, map_Ks, map_Ke), read by lambert
// rather than by tinyobjloader, so that each keeps its line for messages and its options are read
// by a stated grammar: after the keyword, options (a word starting with '-' that names one), then
// the image file's name, which is the rest of the line (it may contain spaces; trailing blanks
// are not part of it). Supported options, which map onto lambert's texture coordinates and
// samplers:
//   -o u [v [w]]   offset of the texture's origin, in texture units (default 0 0)
//   -s u [v [w]]   scale of the texture coordinates (default 1 1); uv' = uv * s + o, in OBJ's
//                  coordinates (v up), before the flip to the image's rows
//   -clamp on|off  on: clamp to the edge texels outside [0, 1] (ClampToEdge) instead of repeating
// Recognised but not supported (their arguments are skipped, the map is drawn without them, with a
// warning naming the file, line and option): -bm, -boost, -mm, -t, -texres, -blendu, -blendv,
// -cc, -imfchan, -type, -colorspace. A supported option with malformed arguments is left out the
// same way. w components are read and ignored (lambert's textures are 2D).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lambert {

struct InputFile;

struct MtlMap {
    uint32_t line = 0;            // 1-based, in the .mtl file
    std::string file;             // the image file's name as written (empty: the statement names none)
    double offset[2] = {0.0, 0.0};
    double scale[2] = {1.0, 1.0};
    bool clamp = false;
    std::vector<std::string> notes;  // "<mtl>: line N: map_Kd: ..." for what was left out
    bool operator==(const MtlMap&) const = default;
};

// One material of a .mtl file as lambert reads it besides what tinyobjloader reports.
struct MtlMaps {
    const InputFile* mtl = nullptr;  // where the map names resolve (null: no .mtl, no maps); owned by the InputFiles
    std::string mtl_name;            // the .mtl as messages call it (InputFile::name)
    std::string name;                // newmtl's name, as tinyobjloader takes it
    bool has_kd = false;             // a Kd statement
    std::optional<MtlMap> ka, kd, ks, ke;
    bool operator==(const MtlMaps&) const = default;
};

// The materials of `text` in the order tinyobjloader's LoadMtl appends them (a material is
// flushed at each `newmtl` when it has a name, and the last one always), lines split as its
// safeGetline splits them (\n, \r\n, lone \r). `mtl` names the file in notes and is where the
// maps' files resolve.
std::vector<MtlMaps> scan_mtl_maps(std::string_view text, const InputFile& mtl);

}  // namespace lambert
