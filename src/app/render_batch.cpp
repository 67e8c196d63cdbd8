#include "app/render_batch.hpp"

#include <map>

#include "app/reference_check.hpp"
#include "image/output_format.hpp"

namespace lambert {

void check_batch(const std::vector<std::string>& inputs, const OutputName& output, const ReferenceOptions& ref,
                 bool output_given, bool to_stdout) {
    if (inputs.size() < 2) return;
    const std::string count = std::to_string(inputs.size()) + " inputs";
    if (to_stdout) throw OutputFormatError("-o - writes one image; " + count + " need a name template such as -o '{model}.png'");
    const bool writes = ref.ref.empty() || output_given;
    if (writes && !output.has_model())
        throw OutputFormatError("-o '" + output.pattern() + "': " + count +
                                " need {model} in the name, or each would overwrite the last (e.g. -o '{model}.png')");
    if (!ref.ref.empty() && !OutputName(ref.ref).has_model())
        throw OutputFormatError("--ref '" + ref.ref + "': " + count + " need {model} in the reference's name");
    if (!ref.diff.empty() && !OutputName(ref.diff).has_model())
        throw OutputFormatError("--diff '" + ref.diff + "': " + count + " need {model} in the diff's name");
    std::map<std::string, std::string> seen;  // {model} -> the input that gave it
    for (const std::string& input : inputs) {
        const std::string model = model_stem(input);
        const auto [it, fresh] = seen.emplace(model, input);
        if (!fresh)
            throw OutputFormatError("inputs '" + it->second + "' and '" + input + "' have the same {model} name '" + model +
                                    "': their files would collide");
    }
}

}  // namespace lambert
