#pragma once
// One layer of a scene on the GPU (the surface, the cell boundaries, the
// points, ...), kept in chunks of a bounded number of primitives, each with
// its own vertex array and buffers.
//
// Why chunks: llvmpipe faults in the pages of a buffer when it is allocated,
// about 3 ms per MB on this project's 2-core machine against 0.07 ms per MB
// to copy into storage it has (glBufferData of 4-256 MB under OSMesa). A
// million cells on bunny00 make a scene of 500 MB, 390 of them the surface:
// in one buffer per array, the frame that allocated them took 2.3-5.4 s. A chunk is allocated when its contents are first
// copied, so the allocation is spread over frames like the copy, within
// upload()'s budget. Storage is kept from scene to scene and grows only.
//
// Indexed triangles are split into runs of triangles, each with its own copy
// of the vertices it uses, re-indexed from 0: a chunk must draw from its own
// buffers alone.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/gl.h"

namespace ccbn::render {

/// The arrays of a layer, owned by the caller until the upload is complete.
struct LayerData {
    struct Attribute {
        const float* data = nullptr;  ///< `components` floats per vertex; null: not used
        int components = 3;
    };
    Attribute attributes[3];  ///< shader locations 0, 1, 2
    size_t vertex_count = 0;
    bool indexed = false;  ///< else the vertices are drawn in order
    const std::uint32_t* indices = nullptr;
    size_t index_count = 0;
};

/// Index positions [begin, end) of an indexed layer (whole triangles) with
/// their own copy of the vertices they use: `vertices` are the layer's,
/// numbered in increasing order, and `indices` point into them.
struct IndexedChunk {
    std::vector<std::uint32_t> vertices, indices;
    std::vector<float> attributes[3];  ///< of `vertices`, for the layer's attributes in use
    /// \throw GLError if an index names no vertex of the layer.
    void gather(const LayerData& layer, size_t begin, size_t end);

private:
    std::vector<std::uint64_t> uses_;  ///< (vertex << 32 | position in the chunk)
};

/// Upload costs, in bytes copied: a byte of storage allocated costs
/// kAllocationCost more. In the viewer, with the optimizer running beside
/// it, a copy took 1.5-2 ms per MB (not the 0.07 of an idle machine) and an
/// allocation some 4 times that.
constexpr size_t kAllocationCost = 4;

class GpuLayer {
public:
    static constexpr long kPrimitivesPerChunk = 30000;  ///< the default

    explicit GpuLayer(int vertices_per_primitive);
    ~GpuLayer();
    GpuLayer(const GpuLayer&) = delete;
    GpuLayer& operator=(const GpuLayer&) = delete;

    /// Starts copying `data`; what is drawn is undefined until uploaded().
    void stage(const LayerData& data, long primitives_per_chunk = kPrimitivesPerChunk);
    /// Copies whole chunks while `budget` lasts, one at least if any is left;
    /// returns the budget left (0 once spent).
    size_t upload(size_t budget);
    bool uploaded() const { return next_chunk_ == chunk_count_; }
    long primitives() const { return primitives_; }
    /// Primitives [first, first + count) as `mode`.
    void draw(GLenum mode, long first, long count) const;
    void draw_all(GLenum mode) const { draw(mode, 0, primitives_); }

private:
    struct Chunk;
    size_t upload_chunk(int k);
    Chunk& chunk(int k);

    int per_primitive_;
    long per_chunk_ = kPrimitivesPerChunk;
    LayerData data_;  ///< as staged (draw() reads only whether it is indexed)
    long primitives_ = 0;
    int chunk_count_ = 0, next_chunk_ = 0;
    std::vector<std::unique_ptr<Chunk>> chunks_;  ///< may hold more than chunk_count_, for later scenes
    IndexedChunk scratch_;  ///< the chunk of indexed triangles being copied
};

}  // namespace ccbn::render
