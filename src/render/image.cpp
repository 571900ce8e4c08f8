#include "render/image.h"

#include <cstdio>
#include <cstring>

#include "util/atomic_file.h"
#include "util/errors.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>
#include <stb_image_write.h>

namespace ccbn::render {

Image flipped_vertically(const Image& image) {
    Image out = image;
    const size_t row = size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
        std::memcpy(&out.rgba[y * row], &image.rgba[(image.height - 1 - y) * row], row);
    return out;
}

Image downsampled(const Image& image, int factor) {
    if (factor <= 1) return image;
    Image out;
    out.width = image.width / factor;
    out.height = image.height / factor;
    out.rgba.resize(size_t(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int dy = 0; dy < factor; ++dy)
                    for (int dx = 0; dx < factor; ++dx) sum += image.pixel(x * factor + dx, y * factor + dy)[c];
                out.rgba[(size_t(y) * out.width + x) * 4 + c] = static_cast<std::uint8_t>(sum / (factor * factor));
            }
    return out;
}

void write_png(const Image& image, const std::string& path) {
    write_file_atomically(
        path,
        [&](std::ostream& out) {
            auto sink = [](void* context, void* data, int size) {
                static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
            };
            if (!stbi_write_png_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
                throw OutputError(path, "PNG encoding failed");
        },
        true);
}

Image read_png(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) throw InputError(path, std::string("cannot read PNG: ") + stbi_failure_reason());
    Image image;
    image.width = w;
    image.height = h;
    image.rgba.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
    return image;
}

std::pair<int, int> parse_image_size(const std::string& text, const std::string& option) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x')
        throw InputError(option, "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
    if (w < 16 || h < 16 || w > 8192 || h > 8192) throw InputError(option, "each side must be in [16, 8192]");
    return {w, h};
}

}  // namespace ccbn::render
