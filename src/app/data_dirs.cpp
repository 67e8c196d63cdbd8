#include "app/data_dirs.hpp"

#include <system_error>

#include "app/build_info.hpp"

namespace lambert {

namespace fs = std::filesystem;

std::string DataLookup::tried_text() const {
    std::string text = "looked in ";
    for (std::size_t i = 0; i < tried.size(); ++i) text += (i ? ", " : "") + tried[i].string();
    return text;
}

fs::path running_executable() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path("lambert") : p;
}

DataLookup find_data_dir(std::string_view name) {
    DataLookup r;
    std::error_code ec;
    const fs::path exe_dir = running_executable().parent_path();
    if (!exe_dir.empty()) r.tried.push_back((exe_dir / build_info::data_from_bin() / name).lexically_normal());
    if (!exe_dir.empty() && fs::equivalent(exe_dir, fs::path(build_info::dev_binary_dir()), ec))
        r.tried.push_back(fs::path(build_info::dev_source_dir()) / name);
    for (const fs::path& p : r.tried)
        if (fs::is_directory(p, ec)) {
            r.found = p;
            break;
        }
    return r;
}

}  // namespace lambert
