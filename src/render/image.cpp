#include "render/image.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

#include "util/output_files.h"
#include "util/errors.h"
#include "util/lowercase.h"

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

ImageFormat image_format_for(const std::string& path) {
    const std::string ext =
        lowercase(path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.')));
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    throw OutputError(path, "unknown image extension (expected .png, .jpg or .jpeg)");
}

void encode_image(const Image& image, ImageFormat format, std::ostream& out) {
    auto sink = [](void* context, void* data, int size) {
        static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
    };
    const bool ok = format == ImageFormat::Png
                        ? stbi_write_png_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4)
                        : stbi_write_jpg_to_func(sink, &out, image.width, image.height, 4, image.rgba.data(), 92);
    if (!ok) throw OutputError(format == ImageFormat::Png ? "PNG" : "JPEG", "encoding failed");
}

void write_image(const Image& image, const std::string& path) {
    const ImageFormat format = image_format_for(path);
    write_file_atomically(path, [&](std::ostream& out) { encode_image(image, format, out); });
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
