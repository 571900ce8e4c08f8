#include "io/ply_reader.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "util/errors.h"

namespace ccbn {
namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Property {
    std::string name;
    std::string type;
    bool is_list = false;
    std::string count_type;
};

struct Element {
    std::string name;
    size_t count = 0;
    std::vector<Property> properties;
};

int type_size(const std::string& type, const std::string& path) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    throw InputError(path, "unknown PLY property type '" + type + "'");
}

template <class T>
T load_scalar(const unsigned char* bytes, bool swap) {
    unsigned char buffer[sizeof(T)];
    for (size_t k = 0; k < sizeof(T); ++k) buffer[k] = swap ? bytes[sizeof(T) - 1 - k] : bytes[k];
    T value;
    std::memcpy(&value, buffer, sizeof(T));
    return value;
}

double decode(const unsigned char* b, const std::string& type, bool swap) {
    if (type == "char" || type == "int8") return load_scalar<signed char>(b, swap);
    if (type == "uchar" || type == "uint8") return load_scalar<unsigned char>(b, swap);
    if (type == "short" || type == "int16") return load_scalar<short>(b, swap);
    if (type == "ushort" || type == "uint16") return load_scalar<unsigned short>(b, swap);
    if (type == "int" || type == "int32") return load_scalar<int>(b, swap);
    if (type == "uint" || type == "uint32") return load_scalar<unsigned>(b, swap);
    if (type == "float" || type == "float32") return load_scalar<float>(b, swap);
    return load_scalar<double>(b, swap);
}

std::vector<Element> parse_header(std::istream& in, Format& format, const std::string& path) {
    std::string line;
    if (!std::getline(in, line) || line.substr(0, 3) != "ply") throw InputError(path, "not a PLY file");
    std::vector<Element> elements;
    bool has_format = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "end_header") {
            if (!has_format) throw InputError(path, "the PLY header has no format line");
            return elements;
        }
        if (word == "format") {
            std::string kind;
            words >> kind;
            has_format = true;
            if (kind == "ascii") format = Format::Ascii;
            else if (kind == "binary_little_endian") format = Format::BinaryLittle;
            else if (kind == "binary_big_endian") format = Format::BinaryBig;
            else throw InputError(path, "unknown PLY format '" + kind + "'");
        } else if (word == "element") {
            Element e;
            if (!(words >> e.name >> e.count)) throw InputError(path, "malformed PLY element line");
            elements.push_back(e);
        } else if (word == "property") {
            if (elements.empty()) throw InputError(path, "PLY property before any element");
            Property p;
            words >> p.type;
            if (p.type == "list") {
                p.is_list = true;
                words >> p.count_type >> p.type;
            }
            if (!(words >> p.name)) throw InputError(path, "malformed PLY property line");
            type_size(p.type, path);
            elements.back().properties.push_back(p);
        }
    }
    throw InputError(path, "the PLY header has no end_header");
}

// Reads one element's rows; the vertex rows are kept, others skipped.
void read_element(std::istream& in, Format format, const Element& e, PlyVertices* keep, const std::string& path) {
    const bool swap = format == Format::BinaryBig;  // this machine is little-endian
    std::string line;
    for (size_t row = 0; row < e.count; ++row) {
        std::istringstream words;
        if (format == Format::Ascii) {
            if (!std::getline(in, line)) throw InputError(path, "the PLY data ends early in element " + e.name);
            words.str(line);
        }
        for (const Property& p : e.properties) {
            auto scalar = [&](const std::string& type) {
                if (format == Format::Ascii) {
                    double v;
                    if (!(words >> v)) throw InputError(path, "malformed PLY value in element " + e.name);
                    return v;
                }
                unsigned char bytes[8];
                if (!in.read(reinterpret_cast<char*>(bytes), type_size(type, path)))
                    throw InputError(path, "the PLY data ends early in element " + e.name);
                return decode(bytes, type, swap);
            };
            if (p.is_list) {
                double count = scalar(p.count_type);
                for (int k = 0; k < static_cast<int>(count); ++k) scalar(p.type);
                continue;
            }
            double value = scalar(p.type);
            if (keep) keep->properties[p.name][row] = value;
        }
    }
}

}  // namespace

PlyVertices read_ply_vertices(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the file (missing or unreadable)");
    Format format = Format::Ascii;
    std::vector<Element> elements = parse_header(in, format, path);
    PlyVertices vertices;
    for (const Element& e : elements) {
        bool is_vertex = e.name == "vertex";
        if (is_vertex) {
            vertices.count = e.count;
            for (const Property& p : e.properties)
                if (!p.is_list) vertices.properties[p.name].assign(e.count, 0.0);
        }
        read_element(in, format, e, is_vertex ? &vertices : nullptr, path);
        if (is_vertex) break;
    }
    return vertices;
}

}  // namespace ccbn
