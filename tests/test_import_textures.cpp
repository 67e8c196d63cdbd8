// Base colour textures in the glTF importer (scene/gltf_textures.hpp) and the texture decoder
// (image/texture_decode.hpp): BoxTextured's sampler and image; an image decoded once however many
// materials and samplers use it; images from a data: URI, a GLB bufferView and a file; PNG and
// JPEG decoded to their texel values; the budgets checked on the header (a 100-byte PNG that
// claims 65535x65535 pixels is refused before anything is allocated); truncated and corrupt
// images refused; a missing image or TEXCOORD_n drawn untextured with a warning; an image uri
// outside the model's folder refused.
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <jpeglib.h>
#include <zlib.h>

#include <glm/mat3x3.hpp>

#include "image/png_encode.hpp"
#include "image/texture_decode.hpp"
#include "scene/input_error.hpp"
#include "support/base64.hpp"
#include "support/import_util.hpp"

namespace lambert {
namespace {

std::string png_bytes(const RgbaImage& img) {
    std::FILE* f = std::tmpfile();
    encode_png(f, img.view());
    std::string out(static_cast<std::size_t>(std::ftell(f)), '\0');
    std::rewind(f);
    EXPECT_EQ(std::fread(out.data(), 1, out.size(), f), out.size());
    std::fclose(f);
    return out;
}

// A baseline JPEG of `img` (alpha dropped) at quality 100, by libjpeg's encoder.
std::string jpeg_bytes(const RgbaImage& img) {
    jpeg_compress_struct c;
    jpeg_error_mgr err;
    c.err = jpeg_std_error(&err);
    jpeg_create_compress(&c);
    unsigned char* buf = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&c, &buf, &size);
    c.image_width = img.width;
    c.image_height = img.height;
    c.input_components = 3;
    c.in_color_space = JCS_RGB;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 100, TRUE);
    c.comp_info[0].h_samp_factor = c.comp_info[0].v_samp_factor = 1;  // no chroma subsampling
    jpeg_start_compress(&c, TRUE);
    std::vector<unsigned char> row(3 * img.width);
    while (c.next_scanline < c.image_height) {
        for (uint32_t x = 0; x < img.width; ++x) std::memcpy(&row[3 * x], img.pixel(x, c.next_scanline), 3);
        JSAMPROW r = row.data();
        jpeg_write_scanlines(&c, &r, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    std::string out(reinterpret_cast<char*>(buf), size);
    std::free(buf);
    return out;
}

RgbaImage checker(uint32_t w, uint32_t h) {
    RgbaImage img{w, h, {}};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const bool on = ((x / 4) + (y / 4)) % 2 == 0;
            img.pixels.insert(img.pixels.end(), {uint8_t(on ? 230 : 20), uint8_t(on ? 120 : 200), uint8_t(x * 8), 255});
        }
    return img;
}

using test::base64;

// A textured triangle: positions and TEXCOORD_0 in a data: URI buffer; `materials` and
// `textures`, `images`, `samplers` as given (JSON text), every primitive using material
// `material` (one primitive per entry).
std::string textured_triangle(const std::string& images, const std::string& textures, const std::string& samplers,
                              const std::string& materials, const std::vector<int>& primitive_materials,
                              const char* uv_attribute = "TEXCOORD_0") {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, uv[6] = {0, 0, 1, 0, 0, 1};
    const std::string data = std::string(reinterpret_cast<const char*>(pos), 36) + std::string(reinterpret_cast<const char*>(uv), 24);
    std::string prims;
    for (const int m : primitive_materials)
        prims += std::string(prims.empty() ? "" : ",") + R"({"attributes":{"POSITION":0,")" + uv_attribute + R"(":1},"material":)" +
                 std::to_string(m) + "}";
    return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)") +
           R"("meshes":[{"primitives":[)" + prims + "]}]," +
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)" +
           R"({"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}],)" +
           R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24}],)" +
           R"("buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,)" + base64(data) + "\"}]," +
           R"("images":)" + images + R"(,"textures":)" + textures + R"(,"samplers":)" + samplers + R"(,"materials":)" + materials + "}";
}

const std::string kOneMaterial = R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])";

TEST(TextureImport, BoxTexturedHasItsImageSamplerAndCoordinates) {
    const Scene s = test::load(test::model_path("box-textured/BoxTextured.gltf"));
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].pixels->width, 211u);
    EXPECT_EQ(s.images[0].pixels->height, 211u);
    ASSERT_EQ(s.textures.size(), 1u);
    const TextureSampler& smp = s.textures[0].sampler;  // magFilter 9729, minFilter 9986, wrapS 33648, wrapT 33071
    EXPECT_EQ(smp.mag, TextureFilter::Linear);
    EXPECT_EQ(smp.min, TextureFilter::Nearest);
    EXPECT_TRUE(smp.mipmaps);
    EXPECT_EQ(smp.mip, TextureFilter::Linear);
    EXPECT_EQ(smp.wrap_u, TextureWrap::MirroredRepeat);
    EXPECT_EQ(smp.wrap_v, TextureWrap::ClampToEdge);
    ASSERT_EQ(s.draws.size(), 1u);
    EXPECT_EQ(s.draws[0].base_texture, 0);
    EXPECT_EQ(s.meshes[0].uvs.size(), s.meshes[0].positions.size());
    EXPECT_TRUE(s.warnings.empty());
    // The corner texel is the logo's grey background, the centre texel lies in the hill's green.
    const uint8_t* corner = s.images[0].pixels->pixel(0, 0);
    EXPECT_NEAR(corner[0], corner[1], 8);
    EXPECT_NEAR(corner[1], corner[2], 8);
    const uint8_t* hill = s.images[0].pixels->pixel(105, 160);
    EXPECT_GT(hill[1], hill[0] + 30);
    EXPECT_GT(hill[1], hill[2] + 30);
}

TEST(TextureImport, AnImageIsDecodedOnceHoweverManyMaterialsUseIt) {
    test::TempDir dir;
    const std::string uri = "data:image/png;base64," + base64(png_bytes(checker(16, 8)));
    const std::string gltf = textured_triangle(R"([{"uri":")" + uri + "\"}]", R"([{"source":0},{"source":0,"sampler":0}])",
                                               R"([{"magFilter":9728,"wrapS":33071}])",
                                               R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}},)"
                                               R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}},"emissiveFactor":[0.1,0,0]},)"
                                               R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":1}}}])",
                                               {0, 1, 2, 0});
    const Scene s = test::load(dir.write("shared.gltf", gltf));
    ASSERT_EQ(s.images.size(), 1u);    // one image
    ASSERT_EQ(s.textures.size(), 2u);  // two samplers of it
    EXPECT_EQ(s.textures[0].image, 0u);
    EXPECT_EQ(s.textures[1].image, 0u);
    EXPECT_EQ(s.textures[1].sampler.mag, TextureFilter::Nearest);
    EXPECT_EQ(s.textures[1].sampler.wrap_u, TextureWrap::ClampToEdge);
    EXPECT_EQ(s.textures[1].sampler.wrap_v, TextureWrap::Repeat);  // glTF's default
    ASSERT_EQ(s.draws.size(), 4u);
    EXPECT_EQ(s.draws[0].base_texture, 0);
    EXPECT_EQ(s.draws[1].base_texture, 0);
    EXPECT_EQ(s.draws[2].base_texture, 1);
    const RgbaImage want = checker(16, 8);
    EXPECT_EQ(s.images[0].pixels->pixels, want.pixels);
}

TEST(TextureImport, ImagesFromAFileAndAGlbBufferView) {
    test::TempDir dir;
    const RgbaImage img = checker(8, 8);
    dir.write("tex.png", png_bytes(img));
    const Scene file = test::load(dir.write("file.gltf", textured_triangle(R"([{"uri":"tex.png"}])", R"([{"source":0}])", "[]",
                                                                           kOneMaterial, {0})));
    ASSERT_EQ(file.images.size(), 1u);
    EXPECT_EQ(file.images[0].pixels->pixels, img.pixels);

    // GLB: the JSON chunk, then a BIN chunk with the positions, the coordinates and the PNG.
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, uv[6] = {0, 0, 1, 0, 0, 1};
    std::string bin = std::string(reinterpret_cast<const char*>(pos), 36) + std::string(reinterpret_cast<const char*>(uv), 24);
    const std::string png = png_bytes(img);
    bin += png;
    while (bin.size() % 4) bin += '\0';
    std::string json = std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)") +
                       R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],)" +
                       R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)" +
                       R"({"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}],)" +
                       R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24},)" +
                       R"({"buffer":0,"byteOffset":60,"byteLength":)" + std::to_string(png.size()) + "}]," +
                       R"("buffers":[{"byteLength":)" + std::to_string(bin.size()) + "}]," +
                       R"("images":[{"bufferView":2,"mimeType":"image/png"}],"textures":[{"source":0}],"materials":)" + kOneMaterial + "}";
    while (json.size() % 4) json += ' ';
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = "glTF" + u32(2) + u32(uint32_t(12 + 8 + json.size() + 8 + bin.size())) + u32(uint32_t(json.size())) +
                            "JSON" + json + u32(uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
    const Scene s = test::load(dir.write("view.glb", glb));
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].pixels->pixels, img.pixels);
    EXPECT_EQ(s.draws[0].base_texture, 0);
}

TEST(TextureDecode, PngAndJpegGiveTheirTexels) {
    const RgbaImage img = checker(16, 16);
    const std::string png = png_bytes(img);
    const RgbaImage p = decode_texture({reinterpret_cast<const uint8_t*>(png.data()), png.size()}, "p.png");
    EXPECT_EQ(p.pixels, img.pixels);
    const std::string jpg = jpeg_bytes(img);
    const RgbaImage j = decode_texture({reinterpret_cast<const uint8_t*>(jpg.data()), jpg.size()}, "j.jpg");
    ASSERT_EQ(j.width, 16u);
    ASSERT_EQ(j.height, 16u);
    int worst = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i) worst = std::max(worst, std::abs(int(j.pixels[i]) - int(img.pixels[i])));
    EXPECT_LE(worst, 12);  // quality 100 without subsampling: a few codes at the checker's edges
}

// A 16-bit PNG (colour type 2 RGB or 4 grey + alpha) of the given samples, unfiltered rows.
std::string png16(uint32_t w, uint32_t h, int colour_type, const std::vector<uint16_t>& samples) {
    auto be = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
    auto chunk = [&](const std::string& type, const std::string& data) {
        const std::string td = type + data;
        return be(uint32_t(data.size())) + td + be(uint32_t(crc32(0, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size()))));
    };
    const std::size_t per_row = samples.size() / h;
    std::string raw;
    for (uint32_t y = 0; y < h; ++y) {
        raw += '\0';
        for (std::size_t i = 0; i < per_row; ++i) raw += {char(samples[y * per_row + i] >> 8), char(samples[y * per_row + i] & 0xff)};
    }
    uLongf size = compressBound(uLong(raw.size()));
    std::string z(size, '\0');
    EXPECT_EQ(compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size())), Z_OK);
    z.resize(size);
    const std::string ihdr = be(w) + be(h) + std::string{16, char(colour_type), 0, 0, 0};
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

// 16-bit samples become round(v * 255 / 65535), grey is copied to R, G and B, a missing alpha
// is 255.
TEST(TextureDecode, SixteenBitPngIsScaledToEightBitsWithRounding) {
    const std::vector<uint16_t> rgb = {0, 128, 129, 257, 32767, 32896, 65278, 65279, 65535, 1000, 50000, 65407};
    const std::string a = png16(2, 2, 2, rgb);
    const RgbaImage p = decode_texture({reinterpret_cast<const uint8_t*>(a.data()), a.size()}, "rgb16.png");
    ASSERT_EQ(p.width, 2u);
    ASSERT_EQ(p.height, 2u);
    for (std::size_t i = 0; i < 4; ++i) {
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(int(p.pixels[4 * i + c]), int(std::lround(rgb[3 * i + c] * 255.0 / 65535.0))) << "sample " << 3 * i + c;
        EXPECT_EQ(p.pixels[4 * i + 3], 255);
    }
    const std::vector<uint16_t> grey_alpha = {65535, 0, 32768, 65535, 257, 514, 100, 40000};
    const std::string b = png16(2, 2, 4, grey_alpha);
    const RgbaImage g = decode_texture({reinterpret_cast<const uint8_t*>(b.data()), b.size()}, "ga16.png");
    for (std::size_t i = 0; i < 4; ++i) {
        const int grey = int(std::lround(grey_alpha[2 * i] * 255.0 / 65535.0));
        EXPECT_EQ(int(g.pixels[4 * i]), grey);
        EXPECT_EQ(int(g.pixels[4 * i + 1]), grey);
        EXPECT_EQ(int(g.pixels[4 * i + 2]), grey);
        EXPECT_EQ(int(g.pixels[4 * i + 3]), int(std::lround(grey_alpha[2 * i + 1] * 255.0 / 65535.0)));
    }
}

// A PNG of signature and IHDR claiming w x h (8-bit RGBA), then one tiny IDAT and IEND.
std::string png_claiming(uint32_t w, uint32_t h) {
    auto be = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
    auto chunk = [&](const std::string& type, const std::string& data) {
        const std::string td = type + data;
        return be(uint32_t(data.size())) + td + be(uint32_t(crc32(0, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size()))));
    };
    const std::string ihdr = be(w) + be(h) + std::string{8, 6, 0, 0, 0};
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", std::string("\x78\x9c\x63\x00\x00\x00\x01\x00\x01", 9)) +
           chunk("IEND", "");
}

TEST(TextureDecode, BudgetsAreCheckedOnTheHeaderBeforeDecoding) {
    const std::string bomb = png_claiming(65535, 65535);
    EXPECT_LT(bomb.size(), 100u);
    try {
        decode_texture({reinterpret_cast<const uint8_t*>(bomb.data()), bomb.size()}, "bomb.png");
        ADD_FAILURE() << "a PNG claiming 65535x65535 was decoded";
    } catch (const ImageReadError& e) {
        EXPECT_NE(std::string(e.what()).find("bomb.png"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("texture limit"), std::string::npos) << e.what();
    }
    // 8192 on a side passes the side limit but not the pixel one (8192 x 4096 = 2^25 > 2^24).
    const std::string wide = png_claiming(8192, 4096);
    try {
        decode_texture({reinterpret_cast<const uint8_t*>(wide.data()), wide.size()}, "wide.png");
        ADD_FAILURE() << "a PNG claiming 8192x4096 was decoded";
    } catch (const ImageReadError& e) {
        EXPECT_NE(std::string(e.what()).find("claims 8192x4096 pixels, more than the texture limit"), std::string::npos) << e.what();
    }
    // A JPEG whose SOF claims 60000 x 60000 (libjpeg's own limit is 65500): a real one patched.
    std::string jpg = jpeg_bytes(checker(8, 8));
    const std::size_t sof = jpg.find("\xff\xc0");
    ASSERT_NE(sof, std::string::npos);
    jpg[sof + 5] = jpg[sof + 7] = char(0xea);
    jpg[sof + 6] = jpg[sof + 8] = char(0x60);
    try {
        decode_texture({reinterpret_cast<const uint8_t*>(jpg.data()), jpg.size()}, "bomb.jpg");
        ADD_FAILURE() << "a JPEG claiming 60000x60000 was decoded";
    } catch (const ImageReadError& e) {
        EXPECT_NE(std::string(e.what()).find("claims 60000x60000 pixels"), std::string::npos) << e.what();
    }
}

TEST(TextureDecode, TruncatedAndCorruptImagesAreRefused) {
    const std::string png = png_bytes(checker(32, 32)), jpg = jpeg_bytes(checker(32, 32));
    for (const std::string& cut : {png.substr(0, png.size() / 2), jpg.substr(0, jpg.size() / 2), png.substr(0, 20)}) {
        SCOPED_TRACE(cut.size());
        EXPECT_THROW(decode_texture({reinterpret_cast<const uint8_t*>(cut.data()), cut.size()}, "cut"), ImageReadError);
    }
    const std::string text = "not an image at all";
    EXPECT_THROW(decode_texture({reinterpret_cast<const uint8_t*>(text.data()), text.size()}, "t"), ImageReadError);
}

TEST(TextureImport, BadImagesAreInputErrorsNamingThem) {
    test::TempDir dir;
    dir.write("bomb.png", png_claiming(65535, 65535));
    const std::string png = png_bytes(checker(32, 32));
    dir.write("cut.png", png.substr(0, png.size() / 2));
    struct Case {
        const char* uri;
        const char* says;
    };
    for (const Case& c : {Case{"bomb.png", "claims 65535x65535 pixels"}, Case{"cut.png", "truncated"},
                          Case{"../outside.png", "outside the folder"}}) {
        const std::filesystem::path p =
            dir.write("bad.gltf", textured_triangle(std::string(R"([{"uri":")") + c.uri + "\"}]", R"([{"source":0}])", "[]", kOneMaterial, {0}));
        try {
            test::load(p);
            ADD_FAILURE() << "accepted: " << c.uri;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
        }
    }
    const std::filesystem::path bad_sampler =
        dir.write("sampler.gltf", textured_triangle(R"([{"uri":"x.png"}])", R"([{"source":0,"sampler":0}])", R"([{"wrapS":1234}])",
                                                    kOneMaterial, {0}));
    EXPECT_THROW(test::load(bad_sampler), InputError);
}

TEST(TextureImport, ImagesDecodedInParallelKeepTheirPixelsAndTheirErrors) {
    // Three images: decoded two at a time before the walk; each draw gets its own image's texels,
    // and a broken image named by a material no primitive uses stays unreported, as when decoded
    // one by one. Used, it is an input error.
    test::TempDir dir;
    const RgbaImage a = checker(8, 8), b = checker(16, 4), c = checker(4, 12);
    dir.write("a.png", png_bytes(a));
    dir.write("b.png", png_bytes(b));
    dir.write("c.png", png_bytes(c));
    const std::string cut = png_bytes(checker(32, 32));
    dir.write("cut.png", cut.substr(0, cut.size() / 2));
    const std::string images = R"([{"uri":"a.png"},{"uri":"b.png"},{"uri":"c.png"},{"uri":"cut.png"}])";
    const std::string textures = R"([{"source":0},{"source":1},{"source":2},{"source":3}])";
    std::string materials = "[";
    for (int i = 0; i < 4; ++i)
        materials += std::string(i ? "," : "") + R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":)" + std::to_string(i) + "}}}";
    materials += "]";
    const Scene s = test::load(dir.write("p.gltf", textured_triangle(images, textures, "[]", materials, {2, 0, 1})));
    ASSERT_EQ(s.draws.size(), 3u);
    const RgbaImage* want[3] = {&c, &a, &b};
    for (std::size_t d = 0; d < 3; ++d) {
        ASSERT_GE(s.draws[d].base_texture, 0);
        const Texture& t = s.textures[std::size_t(s.draws[d].base_texture)];
        EXPECT_EQ(s.images[t.image].pixels->pixels, want[d]->pixels) << d;
    }
    EXPECT_THROW(test::load(dir.write("q.gltf", textured_triangle(images, textures, "[]", materials, {0, 3}))), InputError);
}

TEST(TextureImport, KhrTextureTransformMapsTheCoordinates) {
    // The extension's GLSL, written out with glm: translation * rotation * scale applied to
    // (u, v, 1), rotation = mat3(cos, sin, 0, -sin, cos, 0, 0, 0, 1) (column-major).
    test::TempDir dir;
    dir.write("tex.png", png_bytes(checker(4, 4)));
    const double r = 0.7;
    const glm::dmat3 translation(1, 0, 0, 0, 1, 0, 0.25, -0.5, 1);
    const glm::dmat3 rotation(std::cos(r), std::sin(r), 0, -std::sin(r), std::cos(r), 0, 0, 0, 1);
    const glm::dmat3 scale(2.0, 0, 0, 0, 3.0, 0, 0, 0, 1);
    const glm::dmat3 m = translation * rotation * scale;
    const std::string material =
        R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"extensions":{"KHR_texture_transform":)"
        R"({"offset":[0.25,-0.5],"rotation":0.7,"scale":[2,3]}}}}},{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])";
    const Scene s = test::load(dir.write("t.gltf", textured_triangle(R"([{"uri":"tex.png"}])", R"([{"source":0}])", "[]", material, {0, 1})));
    ASSERT_EQ(s.draws.size(), 2u);
    ASSERT_NE(s.draws[0].mesh, s.draws[1].mesh);  // the same accessors, two transforms: two meshes
    const Mesh& moved = s.meshes[s.draws[0].mesh];
    const Mesh& plain = s.meshes[s.draws[1].mesh];
    ASSERT_EQ(moved.uvs.size(), plain.uvs.size());
    for (std::size_t i = 0; i < moved.uvs.size(); ++i) {
        const glm::dvec3 want = m * glm::dvec3(glm::dvec2(plain.uvs[i]), 1.0);
        EXPECT_NEAR(moved.uvs[i].x, want.x, 1e-6) << i;
        EXPECT_NEAR(moved.uvs[i].y, want.y, 1e-6) << i;
    }
    // texCoord in the extension overrides the textureInfo's; a malformed extension is left out.
    const std::string override_set =
        R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"extensions":{"KHR_texture_transform":{"texCoord":1}}}}}])";
    const Scene o = test::load(dir.write("o.gltf", textured_triangle(R"([{"uri":"tex.png"}])", R"([{"source":0}])", "[]", override_set, {0})));
    EXPECT_EQ(o.draws[0].base_texture, -1);  // the triangle has TEXCOORD_0 only
    ASSERT_EQ(o.warnings.size(), 1u);
    EXPECT_NE(o.warnings[0].find("TEXCOORD_1"), std::string::npos) << o.warnings[0];
    const std::string bad = R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"extensions":{"KHR_texture_transform":{"offset":"no"}}}}}])";
    const Scene b = test::load(dir.write("b.gltf", textured_triangle(R"([{"uri":"tex.png"}])", R"([{"source":0}])", "[]", bad, {0})));
    EXPECT_EQ(b.draws[0].base_texture, 0);
    ASSERT_EQ(b.warnings.size(), 1u);
    EXPECT_NE(b.warnings[0].find("KHR_texture_transform"), std::string::npos) << b.warnings[0];
}

TEST(TextureImport, AMissingImageOrTexcoordIsDrawnUntexturedWithAWarning) {
    test::TempDir dir;
    const Scene missing = test::load(dir.write("m.gltf", textured_triangle(R"([{"uri":"nothere.png"}])", R"([{"source":0}])", "[]",
                                                                           kOneMaterial, {0})));
    EXPECT_TRUE(missing.images.empty());
    EXPECT_EQ(missing.draws.at(0).base_texture, -1);
    ASSERT_EQ(missing.warnings.size(), 1u);
    EXPECT_NE(missing.warnings[0].find("nothere.png"), std::string::npos) << missing.warnings[0];
    EXPECT_NE(missing.warnings[0].find("untextured"), std::string::npos) << missing.warnings[0];

    dir.write("tex.png", png_bytes(checker(4, 4)));
    const Scene no_uv = test::load(dir.write("u.gltf", textured_triangle(R"([{"uri":"tex.png"}])", R"([{"source":0}])", "[]",
                                                                         kOneMaterial, {0}, "TEXCOORD_1")));
    EXPECT_EQ(no_uv.draws.at(0).base_texture, -1);
    ASSERT_EQ(no_uv.warnings.size(), 1u);
    EXPECT_NE(no_uv.warnings[0].find("TEXCOORD_0"), std::string::npos) << no_uv.warnings[0];

    const Scene webp = test::load(dir.write("w.gltf", textured_triangle(R"([{"uri":"data:image/webp;base64,UklGRgAAAABXRUJQ"}])",
                                                                        R"([{"source":0}])", "[]", kOneMaterial, {0})));
    EXPECT_EQ(webp.draws.at(0).base_texture, -1);
    EXPECT_EQ(webp.warnings.size(), 1u);
}


// emissiveTexture (with emissiveFactor and KHR_materials_emissive_strength): the draw's emission
// texture; without a base colour texture its TEXCOORD_n set is the mesh's.
TEST(TextureImport, EmissiveTextureIsTheDrawsEmissionTexture) {
    test::TempDir dir;
    dir.write("tex.png", png_bytes(checker(4, 4)));
    dir.write("glow.png", png_bytes(checker(8, 4)));
    const std::string images = R"([{"uri":"tex.png"},{"uri":"glow.png"}])", textures = R"([{"source":0},{"source":1}])";
    const std::string alone =
        R"([{"emissiveTexture":{"index":1,"texCoord":1},"emissiveFactor":[1,0.5,0.25],)"
        R"("extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":2}}}])";
    const Scene a = test::load(dir.write("a.gltf", textured_triangle(images, textures, "[]", alone, {0}, "TEXCOORD_1")));
    ASSERT_EQ(a.draws.size(), 1u);
    EXPECT_EQ(a.draws[0].base_texture, -1);
    ASSERT_GE(a.draws[0].emission_texture, 0);
    EXPECT_EQ(a.textures[std::size_t(a.draws[0].emission_texture)].image, 0u);  // glow.png, the only image read
    EXPECT_EQ(a.images.size(), 1u);
    EXPECT_EQ(a.draws[0].material.emission, glm::dvec3(2.0, 1.0, 0.5));
    EXPECT_EQ(a.meshes[a.draws[0].mesh].uvs.size(), 3u);
    EXPECT_TRUE(a.warnings.empty());

    const std::string both =
        R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}},"emissiveTexture":{"index":1},"emissiveFactor":[1,1,1]}])";
    const Scene b = test::load(dir.write("b.gltf", textured_triangle(images, textures, "[]", both, {0})));
    ASSERT_GE(b.draws.at(0).base_texture, 0);
    ASSERT_GE(b.draws[0].emission_texture, 0);
    EXPECT_NE(b.draws[0].base_texture, b.draws[0].emission_texture);
    EXPECT_TRUE(b.warnings.empty());
}

// KHR_materials_unlit: base colour x texel whatever the lights, drawn as the emission, so the
// base colour texture is the emission texture; the material's emissiveTexture does not count
// (and is not decoded).
TEST(TextureImport, AnUnlitMaterialsBaseColourTextureIsItsEmissionTexture) {
    test::TempDir dir;
    dir.write("tex.png", png_bytes(checker(4, 4)));
    dir.write("glow.png", png_bytes(checker(8, 4)));
    const std::string images = R"([{"uri":"tex.png"},{"uri":"glow.png"}])", textures = R"([{"source":0},{"source":1}])";
    const std::string unlit =
        R"([{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1],"baseColorTexture":{"index":0}},)"
        R"("emissiveTexture":{"index":1},"emissiveFactor":[1,1,1],"extensions":{"KHR_materials_unlit":{}}}])";
    const Scene s = test::load(dir.write("unlit.gltf", textured_triangle(images, textures, "[]", unlit, {0})));
    ASSERT_EQ(s.draws.size(), 1u);
    EXPECT_EQ(s.draws[0].base_texture, -1);
    ASSERT_GE(s.draws[0].emission_texture, 0);
    EXPECT_EQ(s.images.size(), 1u) << "glow.png is not read";
    EXPECT_EQ(s.images.at(s.textures[std::size_t(s.draws[0].emission_texture)].image).pixels->width, 4u);  // tex.png
    EXPECT_EQ(s.draws[0].material.emission, glm::dvec3(0.5, 0.25, 1.0));
    EXPECT_EQ(s.draws[0].material.diffuse, glm::dvec3(0.0));
    EXPECT_EQ(s.meshes[s.draws[0].mesh].uvs.size(), 3u);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(TextureImport, AnEmissiveTextureAtOtherCoordinatesOrMissingIsLeftOutWithAWarning) {
    test::TempDir dir;
    dir.write("tex.png", png_bytes(checker(4, 4)));
    const std::string images = R"([{"uri":"tex.png"}])", textures = R"([{"source":0}])";
    struct Case {
        const char* material;
        const char* says;
        int base;  // the base colour texture the draw keeps
    };
    const Case cases[] = {
        {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}},"emissiveTexture":{"index":0,"texCoord":1},"emissiveFactor":[1,1,1]})",
         "material 0 emissiveTexture: its texCoord differs", 0},
        {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}},"emissiveFactor":[1,1,1],"emissiveTexture":{"index":0,)"
         R"("extensions":{"KHR_texture_transform":{"scale":[2,2]}}}})",
         "material 0 emissiveTexture: its KHR_texture_transform differs", 0},
        {R"({"emissiveTexture":{"index":5},"emissiveFactor":[1,1,1]})",
         "material 0 emissiveTexture: texture 5 does not exist; the emission is drawn untextured", -1},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.says);
        const Scene s = test::load(dir.write("c.gltf", textured_triangle(images, textures, "[]", std::string("[") + c.material + "]", {0})));
        EXPECT_EQ(s.draws.at(0).base_texture, c.base);
        EXPECT_EQ(s.draws[0].emission_texture, -1);
        ASSERT_EQ(s.warnings.size(), 1u);
        EXPECT_NE(s.warnings[0].find(c.says), std::string::npos) << s.warnings[0];
    }
    // A missing image file: a warning naming it, as for a base colour texture.
    const Scene m = test::load(dir.write("m.gltf", textured_triangle(R"([{"uri":"nothere.png"}])", textures, "[]",
                                                                     R"([{"emissiveTexture":{"index":0},"emissiveFactor":[1,1,1]}])", {0})));
    EXPECT_EQ(m.draws.at(0).emission_texture, -1);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("nothere.png"), std::string::npos) << m.warnings[0];
    EXPECT_NE(m.warnings[0].find("the emission is drawn untextured"), std::string::npos) << m.warnings[0];
}

TEST(TextureImport, BadEmissiveImagesAreInputErrorsNamingThem) {
    test::TempDir dir;
    const std::string png = png_bytes(checker(32, 32));
    dir.write("cut.png", png.substr(0, png.size() / 2));
    for (const std::string uri : {"cut.png", "../outside.png"}) {
        const std::filesystem::path p =
            dir.write("bad.gltf", textured_triangle(R"([{"uri":")" + uri + "\"}]", R"([{"source":0}])", "[]",
                                                    R"([{"emissiveTexture":{"index":0},"emissiveFactor":[1,1,1]}])", {0}));
        try {
            test::load(p);
            ADD_FAILURE() << "accepted: " << uri;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(uri == "cut.png" ? "truncated" : "outside the folder"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(uri == "cut.png" ? "cut.png" : "image 0 uri"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace lambert
