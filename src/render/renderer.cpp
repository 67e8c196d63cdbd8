#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include <lambert/embedded_shaders.hpp>
#include "render/draw_constants.hpp"
#include "render/gpu_interface.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_shape.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/pipeline.hpp"

namespace lambert {

namespace {

void write_buffer(VkDevice dev, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, const vk::Buffer& b) {
    VkDescriptorBufferInfo bi{b.handle(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = &bi;
    vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
}

// A UNORM target clamps what it stores to [0, 1]; a float one keeps any value, so the shaders'
// own clamp of Gouraud colours (as GL clamps vertex colours) is for UNORM targets only.
bool clamps_color(VkFormat color) {
    return color != VK_FORMAT_R32G32B32A32_SFLOAT && color != VK_FORMAT_R16G16B16A16_SFLOAT;
}

vk::Buffer storage_buffer(const vk::Context& ctx, std::size_t vec4s) {
    return vk::Buffer(ctx, std::max<std::size_t>(vec4s, 1) * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                      vk::HostAccess::Write);
}

}  // namespace

Renderer::Renderer(const vk::Context& ctx, TargetFormat format, uint32_t frame_slots) : ctx_(ctx), format_(format) {
    const VkDevice dev = ctx.device();
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorSetLayoutBinding bindings[3] = {
        {LAMBERT_FRAME_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},
        {LAMBERT_LIGHTS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr},
        {LAMBERT_MATERIALS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr},
    };
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = 3;
    li.pBindings = bindings;
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &set_layout));
    set_layout_ = vk::UniqueDescriptorSetLayout(dev, set_layout);
    const VkDescriptorSetLayoutBinding texture{LAMBERT_BASE_TEXTURE_BINDING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    li.bindingCount = 1;
    li.pBindings = &texture;
    VkDescriptorSetLayout texture_layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &texture_layout));
    texture_layout_ = vk::UniqueDescriptorSetLayout(dev, texture_layout);

    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame_slots},
                                           {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * frame_slots}};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = frame_slots;
    pi.poolSizeCount = 2;
    pi.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &pool));
    pool_ = vk::UniqueDescriptorPool(dev, pool);

    materials_ = storage_buffer(ctx, 1);
    for (uint32_t i = 0; i < frame_slots; ++i) {
        uniforms_.emplace_back(ctx, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::HostAccess::Write);
        light_buffers_.push_back(storage_buffer(ctx, max_light_vec4s(LAMBERT_MAX_LIGHTS)));
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = pool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &set_layout;
        VkDescriptorSet set = VK_NULL_HANDLE;
        VK_CHECK(vkAllocateDescriptorSets(dev, &ai, &set));
        write_buffer(dev, set, LAMBERT_FRAME_BINDING, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_.back());
        write_buffer(dev, set, LAMBERT_LIGHTS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, light_buffers_.back());
        write_buffer(dev, set, LAMBERT_MATERIALS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, materials_);
        sets_.push_back(set);
    }
}

Renderer::~Renderer() = default;

uint32_t Renderer::closed_meshes() const {
    uint32_t n = 0;
    for (bool c : closed_) n += c ? 1u : 0u;
    return n;
}

namespace {

static_assert(kMaxLights <= LAMBERT_MAX_LIGHTS, "scene/limits.hpp allows more lights than the light buffers hold");

// validate() (scene/limits.hpp) refuses such scenes as input errors; reaching this is a bug.
void check_light_count(const Lighting& lighting, const std::string& scene_name) {
    if (lighting.lights.size() > LAMBERT_MAX_LIGHTS)
        throw std::logic_error("scene '" + scene_name + "' has " + std::to_string(lighting.lights.size()) +
                               " lights; the pipelines hold at most " + std::to_string(LAMBERT_MAX_LIGHTS) +
                               " (validate() should have refused it)");
}

}  // namespace

void Renderer::set_lighting(const Lighting& lighting) {
    check_light_count(lighting, "(lighting)");
    FeatureChoice choice = choose_features(draws_, materials_summary_, lighting, uploaded_.variant, uploaded_.normal_output);
    choice.variant = choice_.variant;  // the variant and its reason stay those of set_scene
    if (all_terms_) widen_to_all_terms(choice.features);
    keep_material_layout(choice.features, uploaded_);
    choice_ = std::move(choice);
    lighting_ = lighting;
}

void Renderer::set_spirv_overrides(std::map<std::string, std::vector<uint32_t>> overrides) {
    std::swap(overrides_, overrides);
    try {
        // Other SPIR-V: every cached pipeline is stale. Built first, so that a failure leaves the
        // cache and the current pipeline as they were.
        BuiltPipeline built = build_pipeline(choice_.features);
        built_.clear();
        built_.push_back(std::move(built));
        use(built_.back());
    } catch (...) {
        std::swap(overrides_, overrides);
        throw;
    }
}

void Renderer::use(const BuiltPipeline& b) {
    pipeline_ = b.pipeline.get();
    layout_ = b.layout.get();
    pipeline_features_ = b.features;
}

std::span<const uint32_t> Renderer::spirv(const char* name) const {
    const auto it = overrides_.find(name);
    return it != overrides_.end() ? std::span<const uint32_t>(it->second) : embedded_spirv(name);
}

void Renderer::set_scene(const Scene& scene, std::optional<Variant> force) { prepare_scene(scene, force, nullptr); }

void Renderer::take_scene(Scene& scene, std::optional<Variant> force) { prepare_scene(scene, force, scene.meshes.data()); }

std::vector<Mesh> Renderer::uploaded_meshes() const {
    std::vector<Mesh> out;
    if (!meshes_) return out;
    for (std::size_t i = 0; i < boxes_.size(); ++i) out.push_back(meshes_->read_back(i));
    return out;
}

void Renderer::prepare_scene(const Scene& scene, std::optional<Variant> force, Mesh* owned) {
    check_light_count(scene.lighting, scene.name);
    for (const Draw& d : scene.draws)
        if (d.mesh >= scene.meshes.size())
            throw std::invalid_argument("scene '" + scene.name + "': a draw refers to mesh " + std::to_string(d.mesh) +
                                        " of " + std::to_string(scene.meshes.size()));
    DrawList draws = prepare_draws(scene);
    const MaterialSummary summary = summarize_materials(draws);
    FeatureChoice choice = choose_features(draws, summary, scene.lighting, force, format_.normal != VK_FORMAT_UNDEFINED);
    if (all_terms_) {
        widen_to_all_terms(choice.features);
        choice.explain.push_back("  every term on: widened on request (Renderer::set_all_terms)");
    }
    const VariantInfo& vi = info(choice.features.variant);

    // The bounds and the closed-mesh analysis first: they read the meshes, which the upload may
    // take (take_scene).
    const auto upload_start = std::chrono::steady_clock::now();
    std::vector<MeshBox> boxes;
    for (const Mesh& m : scene.meshes) boxes.push_back(mesh_box(m.positions));
    std::vector<bool> two_sided(scene.meshes.size(), false), closed(scene.meshes.size(), false);
    for (const Draw& d : scene.draws) two_sided[d.mesh] = two_sided[d.mesh] || d.double_sided;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        if (two_sided[m]) closed[m] = analyse_shape(scene.meshes[m]).outward;
    auto meshes = owned ? std::make_unique<GpuMeshes>(GpuMeshes::taking(ctx_, std::span<Mesh>(owned, scene.meshes.size()),
                                                                        vi.normals, choice.features.vertex_color,
                                                                        choice.features.texture))
                        : std::make_unique<GpuMeshes>(ctx_, scene.meshes, vi.normals, choice.features.vertex_color,
                                                      choice.features.texture);
    upload_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - upload_start).count();
    // Textures only when the pipeline reads them: an untextured scene uploads no image.
    auto textures = choice.features.texture ? std::make_unique<GpuTextures>(ctx_, scene, texture_layout_.get()) : nullptr;
    if (textures) choice.explain.insert(choice.explain.end(), textures->explain().begin(), textures->explain().end());
    MaterialTable table = material_table(draws);
    const std::vector<glm::vec4> packed = pack_materials(table, choice.features);
    vk::Buffer materials = storage_buffer(ctx_, packed.size());
    std::memcpy(materials.mapped(), packed.data(), packed.size() * sizeof(glm::vec4));
    materials.flush();

    // No frame is in flight during set_scene: descriptors and buffers may be replaced.
    for (VkDescriptorSet set : sets_)
        write_buffer(ctx_.device(), set, LAMBERT_MATERIALS_BINDING, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, materials);
    materials_ = std::move(materials);
    meshes_ = std::move(meshes);
    textures_ = std::move(textures);
    boxes_ = std::move(boxes);
    closed_ = std::move(closed);
    draws_ = std::move(draws);
    draw_material_ = std::move(table.draw_material);
    uploaded_ = choice.features;
    materials_summary_ = summary;
    choice_ = std::move(choice);
    lighting_ = scene.lighting;
    background_ = scene.background;
    create_pipeline();
}

void Renderer::create_pipeline() {
    const ShaderFeatures& f = choice_.features;
    for (const BuiltPipeline& b : built_)
        if (b.features == f) {  // this shape was built before (an earlier scene, or lighting)
            use(b);
            return;
        }
    built_.push_back(build_pipeline(f));
    use(built_.back());
}

Renderer::BuiltPipeline Renderer::build_pipeline(const ShaderFeatures& f) {
    const VariantInfo& v = info(f.variant);
    const VkDevice dev = ctx_.device();
    VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, push_constant_bytes(f)};
    // No texture set where no texture is read; one per map read (all of the same layout).
    std::vector<VkDescriptorSetLayout> set_layouts{set_layout_.get()};
    static_assert(LAMBERT_TEXTURE_SET == 1 && LAMBERT_MAP_SET_FIRST == 2, "the texture sets follow set 0");
    for (std::size_t i = 0; i < texture_sets(f).size(); ++i) set_layouts.push_back(texture_layout_.get());
    if (set_layouts.size() > ctx_.properties().limits.maxBoundDescriptorSets)
        throw std::runtime_error("the scene's texture maps need " + std::to_string(set_layouts.size()) +
                                 " descriptor sets; the device binds at most " +
                                 std::to_string(ctx_.properties().limits.maxBoundDescriptorSets));
    VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    li.setLayoutCount = static_cast<uint32_t>(set_layouts.size());
    li.pSetLayouts = set_layouts.data();
    li.pushConstantRangeCount = 1;
    li.pPushConstantRanges = &range;
    VkPipelineLayout raw_layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineLayout(dev, &li, nullptr, &raw_layout));
    vk::UniquePipelineLayout layout(dev, raw_layout);

    vk::GraphicsPipelineDesc desc;
    const ModulePair modules = shader_modules(f);
    desc.vertex_spirv = spirv(modules.vertex);
    desc.fragment_spirv = spirv(modules.fragment);
    desc.streams.push_back({LAMBERT_ATTR_POSITION, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)});
    if (v.normals) desc.streams.push_back({LAMBERT_ATTR_NORMAL, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)});
    if (f.vertex_color) desc.streams.push_back({LAMBERT_ATTR_COLOR, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)});
    if (f.texture) desc.streams.push_back({LAMBERT_ATTR_UV, VK_FORMAT_R32G32_SFLOAT, sizeof(glm::vec2)});
    desc.layout = layout.get();
    desc.color_format = format_.color;
    desc.depth_format = format_.depth;
    desc.normal_format = format_.normal;
    desc.samples = format_.samples;
    desc.specialization = specialization_constants(f, clamps_color(format_.color));
    vk::UniquePipeline pipeline = vk::create_graphics_pipeline(dev, desc);
    ++pipelines_built_;
    return {f, std::move(pipeline), std::move(layout)};
}

PixelRect Renderer::area_of_frame(const Attachments& target, const std::optional<PixelRect>& covered,
                                  const float (&color)[4], float depth) const {
    const PixelRect full = full_rect(target.extent);
    KeptContents* kept = target.kept;
    if (!kept) return full;
    const PixelRect drawn = covered ? *covered : full;
    PixelRect area = full;
    if (restrict_area_ && kept->known && kept->extent.width == target.extent.width &&
        kept->extent.height == target.extent.height && std::memcmp(kept->color, color, sizeof kept->color) == 0 &&
        kept->depth == depth)
        area = join(drawn, kept->drawn);
    // Vulkan wants a render area of at least one pixel: one pixel cleared to what it holds.
    if (area.empty()) area = {0, 0, 1, 1};
    // Outside `drawn` (and inside `area`) this frame clears and draws nothing else; outside `area`
    // the pixels held the same clear values already.
    kept->known = true;
    kept->extent = target.extent;
    kept->drawn = drawn;
    std::memcpy(kept->color, color, sizeof kept->color);
    kept->depth = depth;
    return area;
}

void Renderer::record(VkCommandBuffer cmd, uint32_t slot, const Camera& camera, const Attachments& target) {
    if (!pipeline_) throw std::logic_error("Renderer::record before set_scene");
    if (!(choice_.features == pipeline_features_)) create_pipeline();  // set_lighting changed the terms or light kinds
    if (target.samples != format_.samples || (target.samples != VK_SAMPLE_COUNT_1_BIT && !target.resolve))
        throw std::logic_error("Renderer::record: the attachments' sample count differs from the renderer's format, or a "
                               "multisampled target has no resolve image");
    FrameUniforms u{};
    const double aspect = double(target.extent.width) / target.extent.height;
    u.view_proj = glm::mat4(projection(camera, aspect, depth_mapping_) * view_rotation(camera));
    // The culling tests read reverse-Z clip space whatever the mapping: both bound the same volume.
    const glm::dmat4 clip_from_world = projection(camera, aspect) * view_rotation(camera);
    u.ambient = glm::vec4(glm::vec3(lighting_.ambient), 0.0f);
    u.viewer_axis = glm::vec4(glm::vec3(glm::normalize(camera.eye - camera.target)), 0.0f);
    std::memcpy(uniforms_.at(slot).mapped(), &u, sizeof u);
    uniforms_[slot].flush();
    const std::vector<glm::vec4> lights = pack_lights(lighting_, choice_.features, camera);
    if (lights.size() * sizeof(glm::vec4) > light_buffers_.at(slot).size())
        throw std::logic_error("Renderer::record: the packed lights exceed the light buffer");
    std::memcpy(light_buffers_[slot].mapped(), lights.data(), lights.size() * sizeof(glm::vec4));
    light_buffers_[slot].flush();

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = transparent_ ? VkClearColorValue{{0.0f, 0.0f, 0.0f, 0.0f}}
                                          : VkClearColorValue{{float(background_.r), float(background_.g),
                                                               float(background_.b), 1.0f}};
    if (target.samples != VK_SAMPLE_COUNT_1_BIT) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = target.resolve;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;  // only the resolved image is kept
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = target.keep_depth && target.samples == VK_SAMPLE_COUNT_1_BIT ? VK_ATTACHMENT_STORE_OP_STORE
                                                                                 : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    if (target.keep_depth && target.samples != VK_SAMPLE_COUNT_1_BIT) {
        if (!target.depth_resolve) throw std::logic_error("Renderer::record: kept multisampled depth needs depth_resolve");
        depth.resolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;  // the mode every device has
        depth.resolveImageView = target.depth_resolve;
        depth.resolveImageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    }
    // Reverse-Z: depth 1 at the near plane, 0 at the far one (or infinity); cleared to the far end.
    const bool reverse = depth_mapping_ == DepthMapping::Reverse;
    depth.clearValue.depthStencil = {reverse ? 0.0f : 1.0f, 0};
    // The normal channels: 0 where nothing is drawn; with MSAA sample 0 resolved (the mode an
    // integer format must use), the normal of the surface that covers sample 0, like the depth.
    VkRenderingAttachmentInfo attachments[2] = {color, {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO}};
    VkRenderingAttachmentInfo& normal = attachments[LAMBERT_NORMAL_ATTACHMENT];
    const bool normal_channels = format_.normal != VK_FORMAT_UNDEFINED;
    if (normal_channels) {
        if (!target.normal || (target.samples != VK_SAMPLE_COUNT_1_BIT && !target.normal_resolve))
            throw std::logic_error("Renderer::record: a renderer with normal channels needs the normal attachments");
        normal.imageView = target.normal;
        normal.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        normal.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        normal.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        normal.clearValue.color = VkClearColorValue{.uint32 = {0, 0, 0, 0}};
        if (target.samples != VK_SAMPLE_COUNT_1_BIT) {
            normal.resolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
            normal.resolveImageView = target.normal_resolve;
            normal.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            normal.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        }
    }
    // Which draws are drawn (frustum culling), and the rectangle they can cover.
    drawn_.assign(draws_.draws.size(), 0);
    culled_ = 0;
    std::optional<PixelRect> covered = PixelRect{};
    for (std::size_t i = 0; i < draws_.draws.size(); ++i) {
        const Draw& d = draws_.draws[i].draw;
        const glm::dmat4 clip_from_model = clip_from_world * camera_relative(camera, d.model);
        if (culling_ && outside_frustum(boxes_[d.mesh], clip_from_model)) {
            ++culled_;
            continue;
        }
        drawn_[i] = 1;
        if (!covered) continue;
        const std::optional<PixelRect> r = covered_rect(boxes_[d.mesh], clip_from_model, target.extent);
        covered = r ? std::optional(join(*covered, *r)) : std::nullopt;
    }
    render_area_ = area_of_frame(target, covered, color.clearValue.color.float32, depth.clearValue.depthStencil.depth);
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{int32_t(render_area_.x0), int32_t(render_area_.y0)},
                     {render_area_.x1 - render_area_.x0, render_area_.y1 - render_area_.y0}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = normal_channels ? 2 : 1;
    ri.pColorAttachments = attachments;
    ri.pDepthAttachment = &depth;
    if (coverage_) vkCmdResetQueryPool(cmd, coverage_.get(), slot, 1);
    vkCmdBeginRendering(cmd, &ri);
    if (coverage_) {
        vkCmdBeginQuery(cmd, coverage_.get(), slot, 0);
        coverage_recorded_.at(slot) = true;
    }

    const VkViewport viewport{0.0f, 0.0f, float(target.extent.width), float(target.extent.height), 0.0f, 1.0f};
    const VkRect2D scissor = ri.renderArea;
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    // GREATER, not GREATER_OR_EQUAL: at equal depth the first draw keeps the pixel, as with LESS before.
    vkCmdSetDepthCompareOp(cmd, reverse ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &sets_[slot], 0, nullptr);

    if (!draws_.draws.empty()) {  // every mesh lives in the same buffers: bound once, binding == location
        const VkDeviceSize offset = 0;
        const VkBuffer positions = meshes_->positions(), normals = meshes_->normals(), colors = meshes_->colors(),
                       uvs = meshes_->uvs();
        vkCmdBindVertexBuffers(cmd, LAMBERT_ATTR_POSITION, 1, &positions, &offset);
        if (info(choice_.features.variant).normals) vkCmdBindVertexBuffers(cmd, LAMBERT_ATTR_NORMAL, 1, &normals, &offset);
        if (choice_.features.vertex_color) vkCmdBindVertexBuffers(cmd, LAMBERT_ATTR_COLOR, 1, &colors, &offset);
        if (choice_.features.texture) vkCmdBindVertexBuffers(cmd, LAMBERT_ATTR_UV, 1, &uvs, &offset);
        vkCmdBindIndexBuffer(cmd, meshes_->indices(), 0, VK_INDEX_TYPE_UINT32);
    }
    back_culled_ = 0;
    const std::vector<TextureMap> maps = texture_sets(choice_.features);
    std::array<VkDescriptorSet, 4> bound_texture{};
    for (std::size_t i = 0; i < draws_.draws.size(); ++i) {
        if (!drawn_[i]) continue;
        const PreparedDraw& d = draws_.draws[i];
        const glm::dmat4 clip_from_model = clip_from_world * camera_relative(camera, d.draw.model);
        bool cull_back = !d.draw.double_sided;
        if (!cull_back && closed_back_culling_ && closed_[d.draw.mesh] && d.normal.cls != TransformClass::Singular &&
            beyond_near_plane(boxes_[d.draw.mesh], clip_from_model)) {
            cull_back = true;
            ++back_culled_;
        }
        const MeshRange& mesh = meshes_->range(d.draw.mesh);
        vkCmdSetCullMode(cmd, cull_back ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE);
        // Meshes wind front faces counter-clockwise; the y-flipped projection and Vulkan's
        // y-down framebuffer cancel out, so CCW stays front. A mirrored transform reverses it.
        vkCmdSetFrontFace(cmd, d.normal.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
        for (std::size_t m = 0; m < maps.size(); ++m) {  // set 1 on: the draw's textures (white without), bound when they change
            const VkDescriptorSet t = textures_->set(textures_on_ ? map_texture(d.draw, maps[m]) : -1);
            if (t != bound_texture[m])
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, LAMBERT_TEXTURE_SET + uint32_t(m), 1, &t,
                                        0, nullptr);
            bound_texture[m] = t;
        }
        to_shader(cmd, layout_, choice_.features, make_draw_constants(d, camera, choice_.features, draw_material_[i]));
        vkCmdDrawIndexed(cmd, mesh.index_count, 1, mesh.first_index, mesh.vertex_offset, 0);
    }
    if (coverage_) vkCmdEndQuery(cmd, coverage_.get(), slot);
    vkCmdEndRendering(cmd);
}

void Renderer::set_coverage_query(bool on) {
    if (!on) {
        coverage_ = {};
        coverage_recorded_.clear();
        return;
    }
    if (coverage_) return;
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_OCCLUSION;
    qi.queryCount = static_cast<uint32_t>(uniforms_.size());  // one per frame slot
    VkQueryPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(ctx_.device(), &qi, nullptr, &pool));
    coverage_ = vk::Unique<VkQueryPool, vkDestroyQueryPool>(ctx_.device(), pool);
    coverage_recorded_.assign(uniforms_.size(), false);
}

std::optional<uint64_t> Renderer::covered_samples(uint32_t slot) const {
    if (!coverage_ || !coverage_recorded_.at(slot)) return std::nullopt;
    uint64_t samples = 0;
    VK_CHECK(vkGetQueryPoolResults(ctx_.device(), coverage_.get(), slot, 1, sizeof samples, &samples, sizeof samples,
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return samples;
}

}  // namespace lambert
