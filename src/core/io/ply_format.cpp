#include "io/ply_format.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "io/input_file.h"
#include "io/text_lines.h"
#include "util/errors.h"
#include "util/parse_number.h"

namespace ccbn {
namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct PropertySpec {
    std::string name;
    PlyType type = PlyType::Float32;
    bool is_list = false;
    PlyType count_type = PlyType::UInt8;
};

struct ElementSpec {
    std::string name;
    size_t count = 0;
    std::vector<PropertySpec> properties;
};

struct Header {
    Format format = Format::Ascii;
    std::vector<ElementSpec> elements;
    size_t data_offset = 0;
    int lines = 0;  ///< header lines, for the line numbers of ascii data
};

struct TypeName {
    const char* name;
    PlyType type;
};
constexpr TypeName kTypeNames[] = {
    {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
    {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
    {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
    {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
    {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
    {"float64", PlyType::Float64},
};

size_t type_size(PlyType type) {
    switch (type) {
        case PlyType::Int8:
        case PlyType::UInt8: return 1;
        case PlyType::Int16:
        case PlyType::UInt16: return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 8;
}

PlyType parse_type(std::string_view word, const std::string& where) {
    for (const TypeName& t : kTypeNames)
        if (word == t.name) return t.type;
    throw InputError(where + "unknown property type '" + std::string(word) + "'");
}

std::string header_where(const std::string& path, int line) { return path + ": header " + line_prefix(line); }

void parse_property(LineTokens& words, Header& header, const std::string& where) {
    if (header.elements.empty()) throw InputError(where + "a property before any element");
    PropertySpec p;
    std::string_view type = words.next();
    if (type == "list") {
        p.is_list = true;
        p.count_type = parse_type(words.next(), where);
        if (!is_integer(p.count_type))
            throw InputError(where + "the count type of a list must be an integer type, not " + to_string(p.count_type));
        type = words.next();
    }
    p.type = parse_type(type, where);
    p.name = std::string(words.next());
    if (p.name.empty() || !words.at_end()) throw InputError(where + "malformed property line");
    for (const PropertySpec& other : header.elements.back().properties)
        if (other.name == p.name) throw InputError(where + "property '" + p.name + "' is declared twice");
    header.elements.back().properties.push_back(p);
}

void parse_element(LineTokens& words, Header& header, const std::string& where) {
    ElementSpec e;
    e.name = std::string(words.next());
    const std::string_view count = words.next();
    const std::optional<std::int64_t> n = parse_integer(count);
    if (e.name.empty() || !n || !words.at_end()) throw InputError(where + "malformed element line");
    if (*n < 0) throw InputError(where + "element " + e.name + " has a negative count (" + std::string(count) + ")");
    e.count = static_cast<size_t>(*n);
    header.elements.push_back(e);
}

Header parse_header(std::string_view bytes, const std::string& path) {
    Header header;
    size_t offset = 0;
    bool has_format = false;
    for (int line_number = 1;; ++line_number) {
        const size_t newline = bytes.find('\n', offset);
        if (newline == std::string_view::npos) throw InputError(path, "the PLY header has no end_header line");
        std::string_view line = bytes.substr(offset, newline - offset);
        offset = newline + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::string where = header_where(path, line_number);
        LineTokens words(line);
        const std::string_view keyword = words.next();
        if (line_number == 1) {
            if (keyword != "ply" || !words.at_end()) throw InputError(path, "not a PLY file (the first line is not 'ply')");
            continue;
        }
        if (keyword == "end_header") {
            if (!has_format) throw InputError(path, "the PLY header has no format line");
            header.data_offset = offset;
            header.lines = line_number;
            return header;
        }
        if (keyword == "format") {
            const std::string_view kind = words.next();
            if (kind == "ascii") header.format = Format::Ascii;
            else if (kind == "binary_little_endian") header.format = Format::BinaryLittle;
            else if (kind == "binary_big_endian") header.format = Format::BinaryBig;
            else throw InputError(where + "unknown PLY format '" + std::string(kind) + "'");
            has_format = true;
        } else if (keyword == "element") {
            parse_element(words, header, where);
        } else if (keyword == "property") {
            parse_property(words, header, where);
        } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
            throw InputError(where + "unknown header line '" + std::string(keyword) + "'");
        }
    }
}

/// The fewest bytes a row can take: a list may be empty, an ascii value is
/// at least one character and a separator.
size_t min_row_bytes(const ElementSpec& e, Format format) {
    size_t bytes = 0;
    for (const PropertySpec& p : e.properties)
        bytes += format == Format::Ascii ? 2 : type_size(p.is_list ? p.count_type : p.type);
    return bytes;
}

void check_counts_fit(const Header& header, size_t data_bytes, const std::string& path) {
    double needed = 0;  // in double: counts of 10^18 rows must not wrap around
    for (const ElementSpec& e : header.elements) {
        needed += static_cast<double>(e.count) * static_cast<double>(min_row_bytes(e, header.format));
        if (needed > static_cast<double>(data_bytes))
            throw InputError(path, "element " + e.name + ": the header announces " + std::to_string(e.count) +
                                       " rows but the file holds only " + std::to_string(data_bytes) +
                                       " bytes of data (truncated, or a wrong count)");
    }
}

bool fits(double value, PlyType type) {
    switch (type) {
        case PlyType::Int8: return value >= -128 && value <= 127;
        case PlyType::UInt8: return value >= 0 && value <= 255;
        case PlyType::Int16: return value >= -32768 && value <= 32767;
        case PlyType::UInt16: return value >= 0 && value <= 65535;
        case PlyType::Int32: return value >= -2147483648.0 && value <= 2147483647.0;
        case PlyType::UInt32: return value >= 0 && value <= 4294967295.0;
        default: return true;
    }
}

PlyElementData empty_columns(const ElementSpec& e) {
    PlyElementData data;
    data.name = e.name;
    data.count = e.count;
    for (const PropertySpec& p : e.properties) {
        if (p.is_list) {
            data.lists.push_back({p.name, p.type, {0}, {}});
            data.lists.back().start.reserve(e.count + 1);
        } else {
            data.scalars.push_back({p.name, p.type, {}});
            data.scalars.back().values.reserve(e.count);
        }
    }
    return data;
}

std::string row_where(const std::string& path, const ElementSpec& e, size_t row) {
    return path + ": element " + e.name + " " + std::to_string(row) + ": ";
}

// --- ascii -----------------------------------------------------------------

[[noreturn]] void throw_bad_value(std::string_view token, PlyType type, const std::string& where,
                                  const std::string& property) {
    if (token.empty()) throw InputError(where + "the row ends before property " + property);
    throw InputError(where + "property " + property + ": '" + std::string(token) + "' is not " +
                     (is_integer(type) ? std::string("a ") + to_string(type) : std::string("a number")));
}

template <class Where>
double ascii_value(LineTokens& tokens, PlyType type, const Where& where, const std::string& property) {
    const std::string_view token = tokens.next();
    if (is_integer(type)) {
        const std::optional<std::int64_t> v = parse_integer(token);
        if (!v || !fits(static_cast<double>(*v), type)) throw_bad_value(token, type, where(), property);
        return static_cast<double>(*v);
    }
    const std::optional<double> v = parse_real(token);
    if (!v) throw_bad_value(token, type, where(), property);
    return *v;
}

void read_ascii(std::string_view data, const Header& header, const std::string& path, PlyData& out) {
    TextLines lines(data, '\0');
    std::string_view line;
    for (const ElementSpec& e : header.elements) {
        PlyElementData columns = empty_columns(e);
        for (size_t row = 0; row < e.count; ++row) {
            if (!lines.next(line))
                throw InputError(row_where(path, e, row) + "the file ends here (" + std::to_string(row) + " of " +
                                 std::to_string(e.count) + " rows)");
            auto where = [&] {
                return path + ": " + line_prefix(header.lines + lines.line_number()) + "element " + e.name + " " +
                       std::to_string(row) + ": ";
            };
            LineTokens tokens(line);
            size_t scalar = 0, list = 0;
            for (const PropertySpec& p : e.properties) {
                if (!p.is_list) {
                    columns.scalars[scalar++].values.push_back(ascii_value(tokens, p.type, where, p.name));
                    continue;
                }
                PlyListColumn& column = columns.lists[list++];
                const double items = ascii_value(tokens, p.count_type, where, p.name);
                if (items < 0) throw InputError(where() + "property " + p.name + " has a negative count");
                for (double k = 0; k < items; ++k) column.values.push_back(ascii_value(tokens, p.type, where, p.name));
                column.start.push_back(column.values.size());
            }
            if (!tokens.at_end())
                throw InputError(where() + "more values than the element's properties ('" +
                                 std::string(tokens.next()) + "')");
        }
        out.elements.push_back(std::move(columns));
    }
    if (lines.next(line))
        throw InputError(path, line_prefix(header.lines + lines.line_number()) +
                                   "data after the last element the header announces");
}

// --- binary ----------------------------------------------------------------

/// How to read one value of a type: its size and a decoder picked once per
/// property, so the per-value path has no switch on the type.
struct Decoder {
    size_t size;
    double (*decode)(const unsigned char*);
};

template <class T>
double decode_as(const unsigned char* bytes) {
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    return static_cast<double>(v);
}

Decoder decoder_for(PlyType type) {
    switch (type) {
        case PlyType::Int8: return {1, decode_as<std::int8_t>};
        case PlyType::UInt8: return {1, decode_as<std::uint8_t>};
        case PlyType::Int16: return {2, decode_as<std::int16_t>};
        case PlyType::UInt16: return {2, decode_as<std::uint16_t>};
        case PlyType::Int32: return {4, decode_as<std::int32_t>};
        case PlyType::UInt32: return {4, decode_as<std::uint32_t>};
        case PlyType::Float32: return {4, decode_as<float>};
        case PlyType::Float64: return {8, decode_as<double>};
    }
    return {8, decode_as<double>};
}

class BinaryCursor {
public:
    BinaryCursor(std::string_view data, bool swap) : data_(data), swap_(swap) {}
    size_t left() const { return data_.size() - offset_; }

    bool read(const Decoder& d, double& value) {
        if (left() < d.size) return false;
        const unsigned char* at = reinterpret_cast<const unsigned char*>(data_.data()) + offset_;
        offset_ += d.size;
        if (!swap_) {
            value = d.decode(at);
            return true;
        }
        unsigned char bytes[8];
        for (size_t k = 0; k < d.size; ++k) bytes[k] = at[d.size - 1 - k];
        value = d.decode(bytes);
        return true;
    }

private:
    std::string_view data_;
    size_t offset_ = 0;
    bool swap_;
};

void read_binary(std::string_view data, const Header& header, const std::string& path, PlyData& out) {
    const bool swap = header.format == Format::BinaryBig;  // x86 and ARM hosts are little-endian
    BinaryCursor cursor(data, swap);
    for (const ElementSpec& e : header.elements) {
        PlyElementData columns = empty_columns(e);
        std::vector<Decoder> value_decoder, count_decoder;
        for (const PropertySpec& p : e.properties) {
            value_decoder.push_back(decoder_for(p.type));
            count_decoder.push_back(decoder_for(p.count_type));
        }
        for (PlyListColumn& list : columns.lists) list.values.reserve(3 * e.count);  // triangles, mostly
        for (size_t row = 0; row < e.count; ++row) {
            size_t scalar = 0, list = 0;
            for (size_t k = 0; k < e.properties.size(); ++k) {
                const PropertySpec& p = e.properties[k];
                double value = 0;
                if (!p.is_list) {
                    if (!cursor.read(value_decoder[k], value))
                        throw InputError(row_where(path, e, row) + "the file ends in property " + p.name);
                    columns.scalars[scalar++].values.push_back(value);
                    continue;
                }
                PlyListColumn& column = columns.lists[list++];
                double items = 0;
                if (!cursor.read(count_decoder[k], items))
                    throw InputError(row_where(path, e, row) + "the file ends in property " + p.name);
                if (items < 0) throw InputError(row_where(path, e, row) + "property " + p.name + " has a negative count");
                if (items * value_decoder[k].size > cursor.left())
                    throw InputError(row_where(path, e, row) + "the file ends in property " + p.name);
                for (double i = 0; i < items; ++i) {
                    cursor.read(value_decoder[k], value);
                    column.values.push_back(value);
                }
                column.start.push_back(column.values.size());
            }
        }
        out.elements.push_back(std::move(columns));
    }
    if (cursor.left() > 0)
        throw InputError(path, std::to_string(cursor.left()) + " bytes after the last element the header announces");
}

}  // namespace

bool is_integer(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

const char* to_string(PlyType type) {
    switch (type) {
        case PlyType::Int8: return "int8";
        case PlyType::UInt8: return "uint8";
        case PlyType::Int16: return "int16";
        case PlyType::UInt16: return "uint16";
        case PlyType::Int32: return "int32";
        case PlyType::UInt32: return "uint32";
        case PlyType::Float32: return "float32";
        case PlyType::Float64: return "float64";
    }
    return "?";
}

const PlyScalarColumn* PlyElementData::scalar(const std::string& property) const {
    for (const PlyScalarColumn& c : scalars)
        if (c.name == property) return &c;
    return nullptr;
}

const PlyListColumn* PlyElementData::list(const std::string& property) const {
    for (const PlyListColumn& c : lists)
        if (c.name == property) return &c;
    return nullptr;
}

const PlyElementData* PlyData::element(const std::string& name) const {
    for (const PlyElementData& e : elements)
        if (e.name == name) return &e;
    return nullptr;
}

PlyData read_ply(std::string_view bytes, const std::string& path) {
    bytes = without_byte_order_mark(bytes);
    if (bytes.empty()) throw InputError(path, "the file is empty");
    const Header header = parse_header(bytes, path);
    const std::string_view data = bytes.substr(header.data_offset);
    check_counts_fit(header, data.size(), path);
    PlyData out;
    if (header.format == Format::Ascii) read_ascii(data, header, path, out);
    else read_binary(data, header, path, out);
    return out;
}

}  // namespace ccbn
