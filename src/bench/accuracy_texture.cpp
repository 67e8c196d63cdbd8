#include "bench/accuracy_texture.hpp"

#include <cmath>
#include <memory>

namespace lambert::bench {

int TexturedPlane::colour_at(double s, double t) const {
    const auto cell = [&](double c) { return static_cast<int64_t>(std::floor(c / double(square))); };
    return int((cell(s) + cell(t)) & 1);
}

glm::dvec3 TexturedPlane::linear(int index) const {
    const std::array<uint8_t, 3>& c = codes[std::size_t(index)];
    return {srgb_to_linear(c[0] / 255.0), srgb_to_linear(c[1] / 255.0), srgb_to_linear(c[2] / 255.0)};
}

RgbaImage checker_image(const TexturedPlane& plane) {
    RgbaImage img{plane.texels, plane.texels, {}};
    img.pixels.reserve(4ull * plane.texels * plane.texels);
    for (uint32_t j = 0; j < plane.texels; ++j)
        for (uint32_t i = 0; i < plane.texels; ++i) {
            const std::array<uint8_t, 3>& c = plane.codes[std::size_t(plane.colour_at(i + 0.5, j + 0.5))];
            img.pixels.insert(img.pixels.end(), {c[0], c[1], c[2], uint8_t(255)});
        }
    return img;
}

Scene floor_scene(const TexturedPlane& plane, const TextureSampler& sampler) {
    Scene s;
    Mesh m;
    m.name = "textured floor";
    const float x = float(plane.half_width), z0 = float(plane.z_min), z1 = float(plane.z_max);
    m.positions = {{-x, 0.0f, z1}, {x, 0.0f, z1}, {x, 0.0f, z0}, {-x, 0.0f, z0}};  // counter-clockwise from +y
    m.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
    for (const glm::vec3& p : m.positions)
        m.uvs.emplace_back(float(double(p.x) / plane.tile), float(double(p.z) / plane.tile));
    m.indices = {0, 1, 2, 0, 2, 3};
    s.meshes.push_back(std::move(m));
    s.images.push_back({"checker", std::make_shared<const RgbaImage>(checker_image(plane))});
    Texture t;
    t.sampler = sampler;
    s.textures.push_back(t);
    Draw d{0, glm::dmat4(1.0), plane.material, false};
    d.base_texture = 0;
    s.draws.push_back(d);
    return s;
}

const char* filter_key(Filter f) {
    switch (f) {
        case Filter::Nearest: return "nearest";
        case Filter::Linear: return "linear";
        case Filter::Bilinear: return "bilinear";
        case Filter::Trilinear: return "trilinear";
        case Filter::Aniso2: return "aniso2x";
        case Filter::Aniso16: return "aniso16x";
        default: return "";
    }
}

const char* filter_name(Filter f) {
    switch (f) {
        case Filter::Nearest: return "nearest, no mipmaps";
        case Filter::Linear: return "linear, no mipmaps";
        case Filter::Bilinear: return "bilinear, nearest mip";
        case Filter::Trilinear: return "trilinear";
        case Filter::Aniso2: return "anisotropic 2x";
        case Filter::Aniso16: return "anisotropic 16x";
        default: return "none";
    }
}

std::optional<Filter> filter_from_key(const std::string& key) {
    for (Filter f : {Filter::Nearest, Filter::Linear, Filter::Bilinear, Filter::Trilinear, Filter::Aniso2, Filter::Aniso16})
        if (key == filter_key(f)) return f;
    return std::nullopt;
}

TextureSampler sampler_for(Filter f) {
    TextureSampler s;  // linear, linear, mipmaps, linear mip, repeat
    s.anisotropy = 1.0f;
    switch (f) {
        case Filter::Nearest:
            s.mag = s.min = TextureFilter::Nearest;
            s.mipmaps = false;
            break;
        case Filter::Linear: s.mipmaps = false; break;
        case Filter::Bilinear: s.mip = TextureFilter::Nearest; break;
        case Filter::Aniso2: s.anisotropy = 2.0f; break;
        case Filter::Aniso16: s.anisotropy = 16.0f; break;
        default: break;
    }
    return s;
}

}  // namespace lambert::bench
