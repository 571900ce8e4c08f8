#include "render/gpu_layer.h"

#include <algorithm>

namespace ccbn::render {
namespace {

constexpr int kIndexSlot = 3;

}  // namespace

struct GpuLayer::Chunk {
    GLuint vao = 0;
    GLuint buffers[4] = {0, 0, 0, 0};  ///< the three attributes, then the indices
    size_t capacity[4] = {0, 0, 0, 0};

    Chunk() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(4, buffers);
    }
    ~Chunk() {
        glDeleteBuffers(4, buffers);
        glDeleteVertexArrays(1, &vao);
    }
    Chunk(const Chunk&) = delete;
    Chunk& operator=(const Chunk&) = delete;

    /// Copies `bytes` into the slot's buffer, which grows if it must; the cost.
    size_t fill(GLenum target, int slot, const void* data, size_t bytes) {
        glBindBuffer(target, buffers[slot]);
        size_t cost = bytes;
        if (bytes > capacity[slot]) {
            capacity[slot] = bytes + bytes / 8;  // the next snapshot of a run is about as large
            glBufferData(target, static_cast<GLsizeiptr>(capacity[slot]), nullptr, GL_STATIC_DRAW);
            cost += kAllocationCost * capacity[slot];
        }
        if (bytes > 0) glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
        return cost;
    }
};

GpuLayer::GpuLayer(int vertices_per_primitive) : per_primitive_(vertices_per_primitive) {}
GpuLayer::~GpuLayer() = default;

GpuLayer::Chunk& GpuLayer::chunk(int k) {
    while (static_cast<int>(chunks_.size()) <= k) chunks_.push_back(std::make_unique<Chunk>());
    return *chunks_[k];
}

void GpuLayer::stage(const LayerData& data, long primitives_per_chunk) {
    data_ = data;
    per_chunk_ = std::max(primitives_per_chunk, 1L);
    const size_t elements = data.indexed ? data.index_count : data.vertex_count;
    primitives_ = static_cast<long>(elements / per_primitive_);
    chunk_count_ = static_cast<int>((primitives_ + per_chunk_ - 1) / per_chunk_);
    next_chunk_ = 0;
}

size_t GpuLayer::upload(size_t budget) {
    bool first = true;
    while (next_chunk_ < chunk_count_ && (budget > 0 || first)) {
        const size_t cost = upload_chunk(next_chunk_++);
        budget = cost >= budget ? 0 : budget - cost;
        first = false;
    }
    return budget;
}

// The triangles keep their order; the vertices are found by a sort of
// (index, position) pairs, so that no table over all the layer's vertices is
// touched: fresh memory is what costs here.
void IndexedChunk::gather(const LayerData& layer, size_t begin, size_t end) {
    uses_.clear();
    for (size_t i = begin; i < end; ++i) {
        const std::uint32_t v = layer.indices[i];
        if (v >= layer.vertex_count) throw GLError("a scene's triangle names a vertex it does not have");
        uses_.push_back(std::uint64_t(v) << 32 | (i - begin));
    }
    std::sort(uses_.begin(), uses_.end());
    vertices.clear();
    indices.resize(end - begin);
    for (const std::uint64_t use : uses_) {
        const std::uint32_t v = static_cast<std::uint32_t>(use >> 32);
        if (vertices.empty() || vertices.back() != v) vertices.push_back(v);
        indices[use & 0xffffffffu] = static_cast<std::uint32_t>(vertices.size() - 1);
    }
    for (int a = 0; a < 3; ++a) {
        const LayerData::Attribute& attribute = layer.attributes[a];
        attributes[a].clear();
        if (!attribute.data) continue;
        const int c = attribute.components;
        attributes[a].resize(vertices.size() * c);
        for (size_t j = 0; j < vertices.size(); ++j)
            std::copy_n(attribute.data + size_t(vertices[j]) * c, c, attributes[a].data() + j * c);
    }
}

size_t GpuLayer::upload_chunk(int k) {
    const long first = static_cast<long>(k) * per_chunk_;
    const long primitives = std::min(per_chunk_, primitives_ - first);
    const bool indexed = data_.indexed;
    const float* attributes[3];
    size_t vertices;
    if (indexed) {
        const size_t begin = static_cast<size_t>(first) * per_primitive_;
        scratch_.gather(data_, begin, begin + static_cast<size_t>(primitives) * per_primitive_);
        vertices = scratch_.vertices.size();
        for (int a = 0; a < 3; ++a) attributes[a] = data_.attributes[a].data ? scratch_.attributes[a].data() : nullptr;
    } else {
        vertices = static_cast<size_t>(primitives) * per_primitive_;
        const size_t first_vertex = static_cast<size_t>(first) * per_primitive_;
        for (int a = 0; a < 3; ++a) {
            const LayerData::Attribute& attribute = data_.attributes[a];
            attributes[a] = attribute.data ? attribute.data + first_vertex * attribute.components : nullptr;
        }
    }
    Chunk& c = chunk(k);
    glBindVertexArray(c.vao);
    size_t cost = 0;
    for (int a = 0; a < 3; ++a) {
        if (!attributes[a]) {
            glDisableVertexAttribArray(a);
            continue;
        }
        const int components = data_.attributes[a].components;
        cost += c.fill(GL_ARRAY_BUFFER, a, attributes[a], vertices * components * sizeof(float));
        glEnableVertexAttribArray(a);
        glVertexAttribPointer(a, components, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    if (indexed)
        cost += c.fill(GL_ELEMENT_ARRAY_BUFFER, kIndexSlot, scratch_.indices.data(),
                       scratch_.indices.size() * sizeof(std::uint32_t));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return cost;
}

void GpuLayer::draw(GLenum mode, long first, long count) const {
    const long end = std::min(first + count, primitives_);
    for (long p = std::max(first, 0L); p < end;) {
        const int k = static_cast<int>(p / per_chunk_);
        const long chunk_end = std::min(end, (k + 1) * per_chunk_);
        const GLsizei from = static_cast<GLsizei>((p - k * per_chunk_) * per_primitive_);
        const GLsizei n = static_cast<GLsizei>((chunk_end - p) * per_primitive_);
        if (k >= static_cast<int>(chunks_.size())) break;  // not uploaded
        glBindVertexArray(chunks_[k]->vao);
        if (data_.indexed)
            glDrawElements(mode, n, GL_UNSIGNED_INT, reinterpret_cast<const void*>(sizeof(std::uint32_t) * from));
        else
            glDrawArrays(mode, from, n);
        p = chunk_end;
    }
}

}  // namespace ccbn::render
