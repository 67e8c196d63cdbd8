"""The mutations of tests/mutation/run.py: each one a plausible mistake in lambert's code.

id      short name (run.py --only takes these)
file    path in the repository
find    exact text, which must occur exactly once in the file
replace what it becomes
tests   test binaries under build/tests that must notice, each "binary" or "binary:gtest_filter";
        they run in order and the first failure kills the mutation
what    the change in a few words (for the table)
ci      part of the bounded subset that .ci/run runs (about 3 minutes on 2 cores)

Filters keep each run short: they name the tests meant to catch the mistake, not every test that
happens to. A mutation that survives its tests is a missing test; add one, don't drop the mutation.
"""

GLSL = "shaders/lighting.glsl"
REF = "src/math/reference.cpp"

MUTATIONS = [
    # ---- the lighting model in the shader (every pipeline embeds it) ----
    dict(id="ambient-shader", file=GLSL, ci=True,
         find="if (TERM_AMBIENT) c += m.ambient * frame.ambient.rgb;",
         replace="if (TERM_AMBIENT) c += 0.5 * m.ambient * frame.ambient.rgb;",
         what="scene ambient halved",
         tests=["test_lighting:*Ambient*:*Behind*"]),
    dict(id="diffuse-clamp-shader", file=GLSL,
         find="c += m.diffuse * lights.light[rec + L_DIFFUSE].rgb * max(n_dot_l, 0.0);",
         replace="c += m.diffuse * lights.light[rec + L_DIFFUSE].rgb * n_dot_l;",
         what="max(n.L, 0) dropped",
         tests=["test_extreme:*ZeroNaN*", "test_models:*", "test_lighting"]),
    dict(id="specular-exponent-shader", file=GLSL,
         find="return pow_gl(max(dot(n, h * inversesqrt(len2)), 0.0), shininess);",
         replace="return pow_gl(max(dot(n, h * inversesqrt(len2)), 0.0), 0.5 * shininess);",
         what="Blinn-Phong exponent halved",
         tests=["test_lighting_model:*BlinnPhong*"]),
    dict(id="f-step-shader", file=GLSL,
         find="if (TERM_SPECULAR && n_dot_l > 0.0)",
         replace="if (TERM_SPECULAR)",
         what="specular without f_i = [n.L > 0]",
         tests=["test_lighting_model:*Behind*", "test_extreme_lighting:*Grazing*"]),
    dict(id="emission-shader", file=GLSL,
         find="if (TERM_EMISSION) c = m.emission;",
         replace="if (TERM_EMISSION) c = 0.5 * m.emission;",
         what="emission halved",
         tests=["test_lighting_model:*Emission*"]),
    dict(id="attenuation-shader", file=GLSL,
         find="float q = k.x + k.y * d + k.z * d * d;",
         replace="float q = k.x + k.y * d + k.z * d;",
         what="quadratic attenuation k2 d^2 -> k2 d",
         tests=["test_lighting_model:*Attenuates*"]),
    dict(id="spot-exponent-shader", file=GLSL,
         find="float cone = t >= s.w ? pow_gl(max(t, 0.0), s2.x) : 0.0;",
         replace="float cone = t >= s.w ? 1.0 : 0.0;",
         what="spot exponent ignored",
         tests=["test_lighting_model:*Spot*"]),
    dict(id="several-lights-shader", file=GLSL,
         find="uint rec = POINT_BASE + i * POINT_STRIDE;",
         replace="uint rec = POINT_BASE;",
         what="every point light reads the first one's record",
         tests=["test_lighting_model:*SeveralLights*"]),
    dict(id="safe-normalize-shader", file=GLSL,
         find="if (!(len2 > 1e-30) || isinf(len2)) return vec3(0.0);",
         replace="if (!(len2 > 0.0) || isinf(len2)) return vec3(0.0);",
         what="safe_normalize renormalizes tiny normals (threshold 1e-30 -> 0)",
         tests=["test_shader_twins:*SafeNormalize*"]),

    # ---- the same terms in the double-precision reference (checked against OpenGL) ----
    dict(id="ambient-reference", file=REF,
         find="glm::dvec3 c = m.emission + m.ambient * lighting.ambient;",
         replace="glm::dvec3 c = m.emission + m.diffuse * lighting.ambient;",
         what="scene ambient by the diffuse colour",
         tests=["test_gl_reference"]),
    dict(id="emission-reference", file=REF,
         find="glm::dvec3 c = m.emission + m.ambient * lighting.ambient;",
         replace="glm::dvec3 c = m.ambient * lighting.ambient;",
         what="emission left out",
         tests=["test_gl_reference"]),
    dict(id="diffuse-clamp-reference", file=REF,
         find="std::max(n_dot_l, 0.0) * m.diffuse * l.diffuse",
         replace="n_dot_l * m.diffuse * l.diffuse",
         what="max(n.L, 0) dropped",
         tests=["test_gl_reference", "test_stability_lighting"]),
    dict(id="specular-reference", file=REF,
         find="if (len > 1e-6) s = gl_pow(std::max(glm::dot(n, h / len), 0.0), m.shininess);",
         replace="if (len > 1e-6) s = gl_pow(std::max(glm::dot(n, h / len), 0.0), 0.9 * m.shininess);",
         what="Blinn-Phong exponent x0.9",
         tests=["test_gl_reference"]),
    dict(id="f-step-reference", file=REF,
         find="if (n_dot_l > 0.0) {  // f_i",
         replace="if (n_dot_l > -1.0) {  // f_i",
         what="specular without f_i",
         tests=["test_stability_lighting", "test_gl_reference"]),
    dict(id="attenuation-reference", file=REF,
         find="l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d;",
         replace="l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d;",
         what="quadratic attenuation k2 d^2 -> k2 d",
         tests=["test_gl_reference"]),
    dict(id="spot-reference", file=REF,
         find="gl_pow(std::max(t, 0.0), l.spot_exponent)",
         replace="gl_pow(std::max(t, 0.0), 0.5 * l.spot_exponent)",
         what="spot exponent halved",
         tests=["test_gl_reference"]),

    # ---- normals ----
    dict(id="normal-matrix-mirror", file="src/math/normal_matrix.cpp", ci=True,
         find="out.matrix = cof * ((out.mirrored ? -1.0 : 1.0) / cmax);",
         replace="out.matrix = cof * (1.0 / cmax);",
         what="cofactor not negated for mirrored transforms",
         tests=["test_normal_matrix"]),
    dict(id="normal-matrix-upload", file="src/render/draw_constants.cpp",
         find="c.normal_matrix[i] = glm::vec4(glm::vec3(draw.normal.matrix[i]), 0.0f);",
         replace="c.normal_matrix[i] = glm::vec4(glm::vec3(draw.draw.model[i]), 0.0f);",
         what="the GPU gets mat3(model) as the normal matrix",
         tests=["test_ellipsoid:*Matches*"]),

    # ---- variants and the features a pipeline keeps ----
    dict(id="variant-choice", file="src/render/variant.cpp", ci=True,
         find="if (!list.features.general_transform)",
         replace="if (list.features.general_transform)",
         what="rigid variant for non-uniform scale",
         tests=["test_variant_choice"]),
    dict(id="feature-specular", file="src/render/shader_features.cpp",
         find="f.specular = light_specular && materials.specular && vi.normals;",
         replace="f.specular = false;",
         what="specular term never compiled in",
         tests=["test_lighting_model:*BlinnPhong*"]),

    # ---- culling ----
    dict(id="closed-mesh-volume", file="src/scene/mesh_shape.cpp", ci=True,
         find="if (!(volume[t] > kTolerance * radius[t] * radius[t] * radius[t])) return shape;",
         replace="if (!(volume[t] > -kTolerance * radius[t] * radius[t] * radius[t])) return shape;",
         what="flat (zero-volume) shells count as closed and outward",
         tests=["test_closed_culling:MeshShapeTest.*"]),
    dict(id="back-face-culling", file="src/render/renderer.cpp",
         find="bool cull_back = !d.draw.double_sided;",
         replace="bool cull_back = false;",
         what="single-sided surfaces drawn from behind",
         tests=["test_lighting:*Cull*:*cull*:*Back*"]),

    # ---- depth (chosen to hold under either depth convention) ----
    dict(id="depth-write", file="src/vk/pipeline.cpp",
         find="depth.depthWriteEnable = VK_TRUE;",
         replace="depth.depthWriteEnable = VK_FALSE;",
         what="depth writes off",
         tests=["test_occlusion"]),
    dict(id="depth-test", file="src/vk/pipeline.cpp",
         find="depth.depthTestEnable = VK_TRUE;",
         replace="depth.depthTestEnable = VK_FALSE;",
         what="depth test off",
         tests=["test_occlusion"]),

    # ---- the camera the references must not share ----
    dict(id="projection-fov", file="src/math/camera.cpp", ci=True,
         find="p = glm::perspective(glm::radians(cam.fov_y_degrees), aspect, 1.0, 2.0);",
         replace="p = glm::perspective(glm::radians(1.1 * cam.fov_y_degrees), aspect, 1.0, 2.0);",
         what="field of view 10 % too wide",
         tests=["test_reference_camera", "test_lighting"]),

    # ---- importers' limits and the scene reader ----
    dict(id="obj-int-range", file="src/scene/obj_import.cpp", ci=True,
         find="if (!part.empty() && !is_int(part))",
         replace="if (false && !part.empty() && !is_int(part))",
         what="OBJ face indices outside int accepted",
         tests=["test_fuzz_regressions"]),
    dict(id="gltf-unbacked-budget", file="src/scene/gltf_import.cpp",
         find="if (a.bufferView < 0 && (unbacked_read_ += a.count) > kMaxUnbackedElementsPerFile)",
         replace="if (false && a.bufferView < 0 && (unbacked_read_ += a.count) > kMaxUnbackedElementsPerFile)",
         what="no cap on accessors without a bufferView",
         tests=["test_fuzz_regressions"]),
    dict(id="scene-unknown-keys", file="src/scene/json_reader.cpp",
         find="if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {",
         replace="if (false) {",
         what="unknown JSON keys accepted",
         tests=["test_bad_corpus:*unknown_key*"]),

    # ---- output ----
    dict(id="png-filter", file="src/image/png_encode.cpp", ci=True,
         find="    out[0] = 2;\n",
         replace="    out[0] = 1;\n",
         what="rows tagged Sub instead of Up",
         tests=["test_png_encode"]),
    dict(id="exit-validation", file="src/app/cmd_render.cpp", ci=True,
         find="""        std::fprintf(stderr, "lambert: %u validation message(s)\\n", messages->total());
        return kExitVulkan;""",
         replace="""        std::fprintf(stderr, "lambert: %u validation message(s)\\n", messages->total());
        return kExitOk;""",
         what="render exits 0 after validation messages",
         tests=["test_exit_codes:*FailureClass*"]),
    dict(id="capture-turntable", file="src/render/capture.cpp",
         find="options.turn_degrees * std::numbers::pi / 180.0 * k / n",
         replace="options.turn_degrees * std::numbers::pi / 180.0 * (k + 1) / n",
         what="turntable starts one step late",
         tests=["test_capture"]),
]
