// core/io/scene_textures.cpp: named textures (files and procedural ones) and their use.
#include "core/io/scene_textures.h"

#include "core/io/image_io.h"
#include "core/io/scene_json.h"
#include "core/texture/procedural.h"

namespace rs {

namespace {

// One named texture: a file, or a procedural one with its parameters.
Texture readTexture(const Json& value, const JsonPlace& place, const std::filesystem::path& folder,
                    const std::string& name) {
    FieldReader r(value, place);
    if (r.has("file") == r.has("procedural")) place.fail("give a texture either \"file\" or \"procedural\"");
    Texture t;
    if (r.has("file")) {
        std::filesystem::path file = readString(r.get("file"), r.place("file"));
        if (file.is_relative()) {
            std::filesystem::path inScene = folder / file, inAssets = std::filesystem::path(assetsDirectory()) / file;
            std::error_code ec;  // (a name too long for the file system is simply not there)
            file = std::filesystem::exists(inScene, ec) || !std::filesystem::exists(inAssets, ec) ? inScene : inAssets;
        }
        Image image;
        try {
            image = readImage(file.string());
        } catch (const LoadError& e) {
            r.place("file").fail(e.what());  // the scene's field, then the image file's own reason
        }
        if (image.width > kMaxTextureSide || image.height > kMaxTextureSide)
            r.place("file").fail(file.string() + " is " + std::to_string(image.width) + " x " +
                                 std::to_string(image.height) + " texels; a texture has at most " +
                                 std::to_string(kMaxTextureSide) + " a side");
        t = textureFromImage(image, name);
    } else {
        std::string kind = r.choice("procedural", "", {"checkerboard", "fakesphere"});
        if (kind == "checkerboard") {
            int size = r.integer("size", 64, 1, kMaxTextureSide);
            int check = r.integer("check", 8, 1, kMaxTextureSide);
            glm::vec3 colors[2] = {glm::vec3(0), glm::vec3(1)};
            if (r.has("colors")) {
                const Json& list = readArray(r.get("colors"), r.place("colors"), 2);
                if (list.size() != 2) r.place("colors").fail("expected two colors, got " + std::to_string(list.size()));
                for (int i = 0; i < 2; ++i) colors[i] = glm::clamp(readColor(list[i], r.place("colors").index(i)), 0.0f, 1.0f);
            }
            t = makeCheckerboard(size, check, colors[0], colors[1]);
        } else {
            glm::ivec2 size(64);
            if (r.has("size")) {
                const Json& v = r.get("size");
                if (v.is_array()) {
                    std::vector<double> n = readNumbers(v, r.place("size"), 2, 0, 1, kMaxTextureSide);
                    for (int i = 0; i < 2; ++i)
                        if (n[i] != double(int(n[i]))) r.place("size").index(i).fail("expected a whole number of texels");
                    size = glm::ivec2(int(n[0]), int(n[1]));
                } else {
                    size = glm::ivec2(readInteger(v, r.place("size"), 1, kMaxTextureSide));
                }
            }
            t = bakeFakesphere(size.x, size.y);
        }
    }
    r.finish();
    t.name = name;
    return t;
}

}  // namespace

Texture textureFromImage(const Image& image, const std::string& name) {
    Texture t;
    t.name = name;
    t.columns = image.width;
    t.rows = image.height;
    t.texels.resize(std::size_t(image.width) * std::size_t(image.height));
    for (int r = 0; r < image.height; ++r) {
        const std::uint8_t* row = image.at(0, image.height - 1 - r);  // the picture's bottom row first
        for (int c = 0; c < image.width; ++c)
            t.texels[std::size_t(r) * std::size_t(image.width) + std::size_t(c)] =
                glm::u8vec3(row[3 * c], row[3 * c + 1], row[3 * c + 2]);
    }
    return t;
}

std::map<std::string, int> readTextures(const Json& value, const JsonPlace& place, const std::filesystem::path& folder,
                                        Scene& scene) {
    if (!value.is_object()) place.fail("expected an object of named textures, got " + describe(value));
    std::map<std::string, int> byName;
    std::int64_t texels = 0;
    for (const auto& item : value.items()) {
        scene.textures.push_back(readTexture(item.value(), place.field(item.key()), folder, item.key()));
        byName[item.key()] = int(scene.textures.size()) - 1;
        texels += std::int64_t(scene.textures.back().columns) * scene.textures.back().rows;
        if (texels > kMaxSceneTexels)
            place.field(item.key()).fail("the scene's textures come to more than 64 M texels (192 MB) with this one");
    }
    return byName;
}

TextureUse readTextureUse(const Json& value, const JsonPlace& place, const std::map<std::string, int>& byName) {
    TextureUse use;
    auto find = [&](const Json& name, const JsonPlace& at) {
        std::string n = readString(name, at);
        auto found = byName.find(n);
        if (found == byName.end()) at.fail("no texture named " + rs::quoted(n) + " in \"textures\"");
        return found->second;
    };
    if (value.is_string()) {
        use.texture = find(value, place);
        return use;
    }
    FieldReader r(value, place);
    if (!r.has("name")) place.fail("missing the texture's \"name\"");
    use.texture = find(r.get("name"), r.place("name"));
    use.mode = r.choice("mode", "modulate", {"decal", "replace", "modulate"}) == "modulate" ? TextureMode::modulate
                                                                                            : TextureMode::decal;
    use.filter = r.choice("filter", "nearest", {"nearest", "linear"}) == "linear" ? TextureFilter::linear
                                                                                  : TextureFilter::nearest;
    std::string wrap = r.choice("wrap", "repeat", {"repeat", "clamp", "notes"});
    use.wrap = wrap == "clamp" ? TextureWrap::clamp : wrap == "notes" ? TextureWrap::notes : TextureWrap::repeat;
    r.finish();
    return use;
}

}  // namespace rs
