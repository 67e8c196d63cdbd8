// Renderer: turns a Scene into recorded draw commands for any target (offscreen image or, later,
// a swapchain image). It owns the scene's GPU meshes, the pipeline of the chosen variant and the
// per-frame uniform buffers; targets own their images and layout transitions.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <optional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "render/frustum.hpp"
#include "render/gpu_mesh.hpp"
#include "render/gpu_textures.hpp"
#include "render/render_area.hpp"
#include "render/shader_features.hpp"
#include "render/variant.hpp"
#include "scene/draw_list.hpp"
#include "scene/scene.hpp"
#include "vk/handle.hpp"
#include "vk/memory.hpp"

namespace lambert {

namespace vk { class Context; }

struct TargetFormat {
    VkFormat color = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depth = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    // The normal channels' attachment (LAMBERT_NORMAL_ATTACHMENT, R32G32B32A32_UINT), or
    // VK_FORMAT_UNDEFINED: none, and no pipeline has the normal output (ShaderFeatures::normal_output).
    VkFormat normal = VK_FORMAT_UNDEFINED;
};

// Attachments of one frame, already in COLOR_ATTACHMENT_OPTIMAL / DEPTH_ATTACHMENT_OPTIMAL.
// `color` and `depth` have `samples` samples, which must be the renderer's TargetFormat::samples.
// With more than one sample, `resolve` (single-sample, COLOR_ATTACHMENT_OPTIMAL) receives the
// average of the samples at the end of rendering and `color`'s contents are not kept.
struct Attachments {
    VkImageView color = VK_NULL_HANDLE;
    VkImageView depth = VK_NULL_HANDLE;
    VkExtent2D extent{};
    VkImageView resolve = VK_NULL_HANDLE;  // required when samples > 1, unused otherwise
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    // Depth kept after rendering (for a depth readback; otherwise its contents are not stored):
    // 1 sample: `depth` itself; more: `depth_resolve` (single-sample, DEPTH_ATTACHMENT_OPTIMAL)
    // receives sample 0 of each pixel.
    bool keep_depth = false;
    VkImageView depth_resolve = VK_NULL_HANDLE;
    // With TargetFormat::normal: the normal attachment (`samples` samples, cleared to 0) and, with
    // more than one sample, `normal_resolve` (single-sample) that receives sample 0 of each pixel.
    VkImageView normal = VK_NULL_HANDLE;
    VkImageView normal_resolve = VK_NULL_HANDLE;
    // What the stored images hold outside the previous frame's drawn rectangle, for a target
    // whose images keep their contents between frames (render/render_area.hpp); record() reads
    // and updates it. Null: the whole image is cleared and rendered, as for new images.
    KeptContents* kept = nullptr;
};

class Renderer {
public:
    // `frame_slots`: how many frames may be in flight at once (one uniform buffer each).
    Renderer(const vk::Context& ctx, TargetFormat format, uint32_t frame_slots = 1);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // set_scene and set_spirv_overrides replace GPU objects: no frame may be in flight.
    // Prepares `scene` for drawing: derives the variant (or takes `force`), uploads the mesh
    // streams it needs and builds its pipeline. The Scene is not referenced afterwards.
    // The scene must have passed validate() (scene/limits.hpp); more lights than the pipelines
    // hold is a std::logic_error.
    void set_scene(const Scene& scene, std::optional<Variant> force = std::nullopt);
    // set_scene, emptying the scene's meshes as the device takes them (GpuMeshes::taking): each
    // mesh keeps its name, every other part of the scene stays. For a caller that reads no mesh
    // afterwards (a one-shot render), so that the peak memory holds one copy of the mesh data,
    // not the scene's and the device's (docs/performance.md#preparation). The bounds and the
    // closed-mesh analysis are made before the upload; uploaded_meshes() reads the meshes back.
    void take_scene(Scene& scene, std::optional<Variant> force = std::nullopt);
    // The current scene's meshes as uploaded (GpuMeshes::read_back: positions and indices, in
    // vertex-cache order, the same triangles with the same corners), for CPU checks after
    // take_scene. Empty before set_scene.
    std::vector<Mesh> uploaded_meshes() const;
    // Wall time of the last set_scene's mesh work: the upload into GpuMeshes, the bounds and the
    // closed-mesh analysis (the rest of set_scene is mostly the pipeline): `render --timings`.
    double upload_ms() const { return upload_ms_; }
    const VariantChoice& variant() const { return choice_.variant; }
    const TargetFormat& format() const { return format_; }
    // The terms and inputs kept and left out, and why (render/shader_features.hpp).
    const FeatureChoice& features() const { return choice_; }

    // Textures drawn (on by default) or every draw given the white texture, as if it had none (the
    // viewer's toggle): the pipeline and the uploaded images stay.
    void set_textures_shown(bool on) { textures_on_ = on; }
    bool textures_shown() const { return textures_on_; }
    // Bytes of the current scene's texture images on the GPU, mip chains included (0 without).
    uint64_t texture_bytes() const { return textures_ ? textures_->image_bytes() : 0; }

    // Every term on for the next set_scene, used or not (widen_to_all_terms): for tests and
    // benches that compare the widest pipeline with the chosen one.
    void set_all_terms(bool on) { all_terms_ = on; }

    // Replaces the lighting of the current scene (the viewer's toggles and light moves). The
    // variant and the uploaded materials stay: a term the scene was uploaded without stays off
    // (keep_material_layout). More than LAMBERT_MAX_LIGHTS lights is a std::logic_error
    // (validate() refuses them).
    void set_lighting(const Lighting& lighting);
    const Lighting& lighting() const { return lighting_; }

    // SPIR-V to use instead of the embedded shaders, by module name (e.g. "full_vert"),
    // for run-time reload. Rebuilds the pipeline; on failure the previous pipeline and
    // overrides stay in place and the error propagates.
    void set_spirv_overrides(std::map<std::string, std::vector<uint32_t>> overrides);
    const glm::dvec3& background() const { return background_; }
    // Transparent background (off by default; kept across set_scene): record() clears colour to
    // (0, 0, 0, 0) instead of (background, 1), so alpha is 0 where nothing is drawn, 1 where a
    // surface covers the pixel and, with MSAA, the covered share of its samples after the resolve;
    // colour is then premultiplied by that alpha. Surfaces write alpha 1.
    void set_transparent(bool on) { transparent_ = on; }
    bool transparent() const { return transparent_; }

    // Records clear + all draws into `cmd` (between vkCmdBeginRendering/EndRendering it makes
    // itself). Writes the uniform buffer of `slot` from the host now: the caller guarantees the
    // GPU has finished the previous frame that used `slot`.
    void record(VkCommandBuffer cmd, uint32_t slot, const Camera& camera, const Attachments& target);

    // Frustum culling (on by default): record() skips a draw whose mesh bounds lie outside the
    // view frustum (render/frustum.hpp: conservative, never a visible one). culled_draws() is
    // how many draws the last record() skipped.
    void set_frustum_culling(bool on) { culling_ = on; }

    // Render area restriction (on by default): with Attachments::kept, record() clears and
    // renders only the join of the rectangle its drawn draws can cover (covered_rect of each
    // one's bounds; the whole image when one reaches the near plane) and the previous frame's,
    // the rest of the image holding the clear values already — the same pixels as a full-image
    // frame. render_area() is the rectangle the last record() used.
    void set_render_area_restriction(bool on) { restrict_area_ = on; }
    PixelRect render_area() const { return render_area_; }
    uint32_t culled_draws() const { return culled_; }

    // Back faces of closed meshes (on by default): a double-sided draw of a mesh that
    // analyse_shape() found closed and outward is recorded with back-face culling when its
    // transform is not singular and its bounds lie wholly beyond the near plane — the same
    // pixels except depth ties at the silhouette (scene/mesh_shape.hpp). Meshes are analysed
    // at set_scene, and only those some double-sided draw uses. back_culled_draws() counts the
    // double-sided draws the last record() drew this way.
    void set_closed_back_culling(bool on) { closed_back_culling_ = on; }
    uint32_t back_culled_draws() const { return back_culled_; }

    // The depth mapping of the next record(): projection, compare op and clear value together
    // (math/camera.hpp). Reverse-Z by default and everywhere lambert draws; Conventional only for
    // the measurements that compare the two (tests/test_depth_precision.cpp).
    void set_depth_mapping(DepthMapping m) { depth_mapping_ = m; }
    DepthMapping depth_mapping() const { return depth_mapping_; }
    // How many of the scene's meshes are closed and outward (only double-sided ones are analysed).
    uint32_t closed_meshes() const;

    // Pipelines are cached by the features they are specialized on (their shape): set_scene of a
    // scene whose features an earlier scene had, or a set_lighting back to earlier features,
    // reuses the built pipeline (a batch of inputs builds each shape once). The cache lives as
    // long as the renderer; set_spirv_overrides empties it. pipelines_built() counts the
    // pipelines created since construction.
    uint32_t pipelines_built() const { return pipelines_built_; }

    // Coverage counting (off by default; turn it on before the first record()): every record()
    // also counts, with an occlusion query of its slot, the samples of its draws that pass the
    // depth test. After the fence of the slot's last frame, covered_samples(slot) is 0 exactly
    // when no draw covered any sample (the count is not precise otherwise: only "some"); nullopt
    // while off or before the slot's first frame.
    void set_coverage_query(bool on);
    std::optional<uint64_t> covered_samples(uint32_t slot) const;

private:
    struct BuiltPipeline {
        ShaderFeatures features;
        vk::UniquePipeline pipeline;
        vk::UniquePipelineLayout layout;
    };
    // The render area of a frame whose drawn draws can cover `covered` (nullopt: any pixel),
    // from target.kept, which it updates (render/render_area.hpp); the whole image without one.
    PixelRect area_of_frame(const Attachments& target, const std::optional<PixelRect>& covered, const float (&color)[4],
                            float depth) const;
        void create_pipeline();  // the current features' pipeline: from the cache, or built into it
    BuiltPipeline build_pipeline(const ShaderFeatures& f);
    void use(const BuiltPipeline& b);
    std::span<const uint32_t> spirv(const char* name) const;
    // set_scene and take_scene (`owned`: the scene's meshes, emptied as they are uploaded).
    void prepare_scene(const Scene& scene, std::optional<Variant> force, Mesh* owned);

    const vk::Context& ctx_;
    TargetFormat format_;
    vk::UniqueDescriptorSetLayout set_layout_;
    vk::UniqueDescriptorSetLayout texture_layout_;  // set LAMBERT_TEXTURE_SET: one combined image sampler
    vk::UniqueDescriptorPool pool_;
    std::vector<vk::Buffer> uniforms_;
    std::vector<vk::Buffer> light_buffers_;  // one per frame slot, written by record()
    vk::Buffer materials_;                   // the scene's packed materials, written by set_scene
    std::vector<VkDescriptorSet> sets_;

    FeatureChoice choice_;                 // of the current lighting
    ShaderFeatures uploaded_;              // of the scene as set_scene uploaded it
    MaterialSummary materials_summary_;    // of the scene's draws, for set_lighting
    std::vector<uint32_t> draw_material_;  // per draw: its record in materials_
    // The current pipeline, owned by built_. It is specialized on the features
    // (shaders/interface.glsl); a set_lighting that changes them makes record() switch to (or
    // build) another. Pipelines stay in built_ until the renderer goes, so a frame in flight
    // never loses the one it uses.
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    ShaderFeatures pipeline_features_;
    std::vector<BuiltPipeline> built_;
    uint32_t pipelines_built_ = 0;
    bool all_terms_ = false;
    std::map<std::string, std::vector<uint32_t>> overrides_;
    std::unique_ptr<GpuMeshes> meshes_;
    std::unique_ptr<GpuTextures> textures_;  // only when the pipeline reads a texture
    bool textures_on_ = true;
    std::vector<MeshBox> boxes_;  // model-space bounds of each mesh, computed at set_scene
    std::vector<bool> closed_;    // analyse_shape(mesh).outward, for meshes of double-sided draws
    double upload_ms_ = 0.0;
    bool culling_ = true;
    uint32_t culled_ = 0;
    bool restrict_area_ = true;
    PixelRect render_area_;
    std::vector<uint8_t> drawn_;  // per draw of the current record(): not culled
    vk::Unique<VkQueryPool, vkDestroyQueryPool> coverage_;  // one occlusion query per frame slot
    std::vector<bool> coverage_recorded_;
    bool closed_back_culling_ = true;
    uint32_t back_culled_ = 0;
    DepthMapping depth_mapping_ = DepthMapping::Reverse;
    DrawList draws_;
    Lighting lighting_;
    glm::dvec3 background_{0.0};
    bool transparent_ = false;
};

}  // namespace lambert
