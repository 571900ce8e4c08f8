#pragma once
// The whole of an input file in memory, read once: every reader parses from
// this buffer, so a reason such as "missing", "a directory" or "empty" is
// decided in one place.
#include <string>
#include <string_view>

namespace ccbn {

/// A regular file mapped into memory (its pages come from the page cache,
/// nothing is copied); a pipe or device read to its end.
class InputBytes {
public:
    /// \throw FileAccessError naming `path`: missing, unreadable, a directory.
    explicit InputBytes(const std::string& path);
    ~InputBytes();
    InputBytes(const InputBytes&) = delete;
    InputBytes& operator=(const InputBytes&) = delete;
    std::string_view view() const { return view_; }

private:
    void* mapped_ = nullptr;
    size_t mapped_size_ = 0;
    std::string read_;  ///< when not mapped
    std::string_view view_;
};

/// The same as a string (small files: density values, views, lists).
std::string read_input_file(const std::string& path);

/// `text` without a leading UTF-8 byte order mark (some editors write one).
std::string_view without_byte_order_mark(std::string_view text);

}  // namespace ccbn
