#pragma once
// An RGBA8 image in memory, top row first, and its PNG file.
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ccbn::render {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< width * height * 4, top row first

    const std::uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

/// Flips rows (GL reads bottom row first).
Image flipped_vertically(const Image& image);
/// Averages factor x factor blocks (supersampling antialias).
Image downsampled(const Image& image, int factor);
enum class ImageFormat { Png, Jpeg };
/// From the extension: .png, or .jpg / .jpeg. \throw OutputError naming the
/// path for another one (so a JPEG name never holds PNG bytes).
ImageFormat image_format_for(const std::string& path);
/// The image's file bytes (JPEG at quality 92, without alpha).
void encode_image(const Image& image, ImageFormat format, std::ostream& out);
/// Writes the image in the format its name says, atomically.
/// \throw OutputError naming the path.
void write_image(const Image& image, const std::string& path);
/// Reads a PNG (for tests). \throw InputError naming the path.
Image read_png(const std::string& path);
/// "1280x720" -> (1280, 720). \throw InputError naming `option` for other
/// forms or sides out of [16, 8192].
std::pair<int, int> parse_image_size(const std::string& text, const std::string& option = "--size");

}  // namespace ccbn::render
