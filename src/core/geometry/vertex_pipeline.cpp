#include "core/geometry/vertex_pipeline.h"

#include "core/geometry/ff_lighting_four.h"
#include "core/geometry/screen_primitives.h"
#include "core/geometry/shader_vertex_stage.h"
#include "core/sched/worker_pool.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace soft9 {

namespace {

// An index a stream can never hold: FetchVertex's bounds check turns it
// into "nothing read" (index * stride is past any buffer of stride >= 1).
constexpr uint32_t kOutOfRangeIndex = 0xffffffffu;

uint32_t ToFetchIndex(int64_t index) {
    return (index < 0 || index > int64_t(kOutOfRangeIndex)) ? kOutOfRangeIndex : uint32_t(index);
}

// What fetching reads for every vertex of a draw, worked out once: the
// stream views and, for instance-data streams, the instance's element.
struct FetchContext {
    const InputLayout* layout = nullptr;
    VertexStreamView views[kVertexStreams];
    bool instanceData[kVertexStreams] = {};
    bool anyInstanceData = false;
    uint32_t instanceElement[kVertexStreams] = {};

    explicit FetchContext(const VertexSource& source) : layout(source.layout) {
        for (unsigned stream = 0; stream < kVertexStreams; ++stream) {
            const VertexStreamInput& input = source.streams[stream];
            views[stream] = input.view;
            instanceData[stream] = input.instanceData;
            anyInstanceData = anyInstanceData || input.instanceData;
            if (input.instanceData) instanceElement[stream] = source.instance / std::max<uint32_t>(input.divider, 1);
        }
    }
};

// Fetches vertex `vertexIndex` into the Vec4s of `slots` that the layout's
// elements name; false when it reads outside a stream. Each stream reads
// element `vertex`, instance-data streams the instance's element. The other
// slots are left alone: FetchVertex writes every element's whole Vec4 each
// time, so the slots it writes are the same for every vertex of a draw and
// a caller's defaults in the others, set once, stay.
bool FetchInto(const FetchContext& context, int64_t vertexIndex, Vec4* slots) {
    uint32_t elementIndex[kVertexStreams];
    const uint32_t vertex = ToFetchIndex(vertexIndex);
    if (context.anyInstanceData) {
        for (unsigned stream = 0; stream < kVertexStreams; ++stream)
            elementIndex[stream] = context.instanceData[stream] ? context.instanceElement[stream] : vertex;
    } else {
        std::fill_n(elementIndex, kVertexStreams, vertex);  // a few vector stores, no selects
    }
    const bool whole = FetchVertex(*context.layout, context.views, elementIndex, slots);
    return vertex != kOutOfRangeIndex && whole;
}

// FetchInto with every slot set first: absent slots (0, 0, 0, 1).
bool FetchOne(const FetchContext& context, int64_t vertexIndex, Vec4* slots, unsigned slotCount) {
    for (unsigned i = 0; i < slotCount; ++i) slots[i] = {0.0f, 0.0f, 0.0f, 1.0f};
    return FetchInto(context, vertexIndex, slots);
}

// Processes indices[first, first + count) into the same entries of
// out->processed / out->valid (already sized), through fixed function or
// the vertex shader.
void ProcessVertexRange(const VertexSource& source, const FetchContext& context, const FfVertexSetup& setup,
                        const int64_t* indices, size_t first, size_t count, DrawVertices* out) {
    if (source.shader) {
        // Shaders run 16 vertices per batch: fetch everything, then run.
        const unsigned slots = source.shader->inputCount;
        std::vector<Vec4> inputs(count * std::max(slots, 1u));
        for (size_t i = 0; i < count; ++i)
            out->valid[first + i] = FetchOne(context, indices[first + i], inputs.data() + i * slots, slots);
        RunShaderVertices(*source.shader, inputs.data(), count, out->processed.data() + first);
        return;
    }
    // The absent slots' defaults once for the range (FetchInto); RunFfVertexProgram only reads `inputs`.
    Vec4 inputs[kFfInputCount];
    for (Vec4& slot : inputs) slot = {0.0f, 0.0f, 0.0f, 1.0f};
    size_t i = first;
    const auto has = [&](unsigned slot) { return ((setup.presentInputs >> slot) & 1u) != 0; };
    if (!setup.pretransformed && setup.lighting &&
        CanLightFourVertices(setup.lightingSetup, has(kFfNormal0), has(kFfDiffuse), has(kFfSpecular))) {
        // Lit four vertices at a time (the same colors as one by one).
        for (; i + 4 <= first + count; i += 4) {
            LightingInput lighting[4];
            LitColors colors[4];
            for (unsigned j = 0; j < 4; ++j) {
                out->valid[i + j] = FetchInto(context, indices[i + j], inputs);
                RunFfVertexProgramWithoutColors(setup, inputs, &out->processed[i + j], &lighting[j]);
            }
            LightFourVertices(setup.lightingSetup, lighting, colors);
            for (unsigned j = 0; j < 4; ++j) {
                out->processed[i + j].varyings[kVaryingDiffuse] = colors[j].diffuse;
                out->processed[i + j].varyings[kVaryingSpecular] = colors[j].specular;
            }
        }
    }
    for (; i < first + count; ++i) {
        out->valid[i] = FetchInto(context, indices[i], inputs);
        RunFfVertexProgram(setup, inputs, &out->processed[i]);
    }
}

// Vertices per task when a draw's vertices are spread over the workers: a
// multiple of every shader batch size, so that the shader batches are the
// same as on one thread (each vertex's result depends on it alone anyway).
constexpr size_t kVerticesPerTask = 4096;

// Processes the vertices `indices` names into out->processed / out->valid
// (already sized). Every vertex is independent of the others, so large
// draws split them over the worker threads; the results are the same.
void ProcessVertexList(const VertexSource& source, const FfVertexSetup& setup, const std::vector<int64_t>& indices,
                       DrawVertices* out) {
    const FetchContext context(source);
    const size_t tasks = (indices.size() + kVerticesPerTask - 1) / kVerticesPerTask;
    WorkerPool& pool = WorkerPool::Instance();
    if (tasks < 2 || pool.ThreadCount() < 2) {
        ProcessVertexRange(source, context, setup, indices.data(), 0, indices.size(), out);
        return;
    }
    pool.ParallelFor(unsigned(tasks), [&](unsigned task) {
        const size_t first = size_t(task) * kVerticesPerTask;
        ProcessVertexRange(source, context, setup, indices.data(), first,
                           std::min(kVerticesPerTask, indices.size() - first), out);
    });
}

}  // namespace

void ProcessDrawVertices(const VertexSource& source, const FfVertexSetup& setup, const std::vector<int64_t>& sequence,
                         DrawVertices* out) {
    out->processed.clear();
    out->valid.clear();
    out->order.clear();
    if (sequence.empty()) return;
    // A large draw's passes over its sequence (millions of indices) run on
    // the workers where they are independent per entry; the results do not
    // depend on how they are split.
    constexpr size_t kEntriesPerTask = size_t{1} << 16;
    WorkerPool& pool = WorkerPool::Instance();
    const unsigned tasks = unsigned((sequence.size() + kEntriesPerTask - 1) / kEntriesPerTask);
    const bool spread = tasks >= 2 && pool.ThreadCount() >= 2;
    // range(first, stop) over the sequence: whole on this thread for a
    // small draw (no std::function, no allocation), in tasks otherwise.
    const auto forEachTask = [&](auto&& range) {
        if (!spread) return range(size_t{0}, sequence.size());
        pool.ParallelFor(tasks, [&](unsigned task) {
            const size_t first = size_t(task) * kEntriesPerTask;
            range(first, std::min(sequence.size(), first + kEntriesPerTask));
        });
    };
    // The lowest and highest index: per task and then over the tasks for a
    // large draw, directly otherwise (a small draw allocates nothing here).
    int64_t lowestIndex = INT64_MAX, highestIndex = INT64_MIN;
    if (spread) {
        std::vector<std::pair<int64_t, int64_t>> extremes(tasks);
        forEachTask([&](size_t first, size_t stop) {
            const auto [low, high] = std::minmax_element(sequence.begin() + first, sequence.begin() + stop);
            extremes[first / kEntriesPerTask] = {*low, *high};
        });
        for (const auto& [low, high] : extremes) {
            lowestIndex = std::min(lowestIndex, low);
            highestIndex = std::max(highestIndex, high);
        }
    } else {
        const auto [low, high] = std::minmax_element(sequence.begin(), sequence.end());
        lowestIndex = *low;
        highestIndex = *high;
    }
    const int64_t lowest = lowestIndex;
    const uint64_t span = uint64_t(highestIndex - lowestIndex) + 1;

    // Scratch kept per thread for the next draw (a draw never runs inside
    // another on the same thread); see below for when it is given back.
    thread_local std::vector<int64_t> indices;
    thread_local std::vector<uint32_t> slotOf;
    indices.clear();
    if (span <= 2 * uint64_t(sequence.size()) + 64) {
        // The usual case (a mesh's indices cover a compact range): mark the
        // vertices used, process each once, map draw vertices to them.
        slotOf.assign(span, kOutOfRangeIndex);
#pragma GCC unroll 4
        for (int64_t index : sequence) slotOf[size_t(index - lowest)] = 0;
        uint32_t next = 0;
        indices.reserve(span);
        for (uint64_t offset = 0; offset < span; ++offset) {
            if (slotOf[offset] != 0) continue;
            slotOf[offset] = next++;
            indices.push_back(lowest + int64_t(offset));
        }
        out->order.resize(sequence.size());
        // slotOf is this thread's (thread_local): the workers get its data.
        const uint32_t* slots = slotOf.data();
        uint32_t* order = out->order.data();
        if (next == span) {
            // Every vertex of the range is used (a mesh's usual index
            // list): the slot of index - lowest is index - lowest itself.
            forEachTask([&](size_t first, size_t stop) {
                for (size_t i = first; i < stop; ++i) order[i] = uint32_t(sequence[i] - lowest);
            });
        } else {
            forEachTask([&](size_t first, size_t stop) {
#pragma GCC unroll 4
                for (size_t i = first; i < stop; ++i) order[i] = slots[size_t(sequence[i] - lowest)];
            });
        }
    } else {
        // Scattered indices: process per draw vertex, without sharing.
        indices = sequence;
        out->order.resize(sequence.size());
        for (size_t i = 0; i < sequence.size(); ++i) out->order[i] = uint32_t(i);
    }
    out->processed.resize(indices.size());
    out->valid.resize(indices.size());
    ProcessVertexList(source, setup, indices, out);
    // Kept while the draws use a good part of it (the same large mesh
    // frame after frame would otherwise allocate and fault its megabytes in
    // again every frame), given back after a draw that uses less than a
    // quarter of a large one.
    constexpr size_t kKeptEntries = 1u << 16;
    if (indices.capacity() > kKeptEntries && indices.size() * 4 < indices.capacity())
        std::vector<int64_t>().swap(indices);
    if (slotOf.capacity() > kKeptEntries && slotOf.size() * 4 < slotOf.capacity())
        std::vector<uint32_t>().swap(slotOf);
}

void DropPrimitivesWithInvalidVertices(const DrawVertices& vertices, std::vector<AssembledPrimitive>* primitives,
                                       unsigned cornersPerPrimitive) {
    bool allValid = true;
    for (uint8_t valid : vertices.valid) allValid &= valid != 0;
    if (allValid) return;
    std::erase_if(*primitives, [&](const AssembledPrimitive& primitive) {
        for (unsigned corner = 0; corner < cornersPerPrimitive; ++corner) {
            if (!vertices.valid[vertices.order[primitive.vertex[corner]]]) return true;
        }
        return false;
    });
}

void AccumulateClipStatus(const DrawVertices& vertices, const GeometrySettings& settings, const DWORD* codes,
                          size_t codeCount, DWORD* clipUnion, DWORD* clipIntersection) {
    const bool known = codeCount == vertices.processed.size();
    for (size_t i = 0; i < vertices.processed.size(); ++i) {
        if (!vertices.valid[i]) continue;
        const DWORD vertexCodes = known ? codes[i] : ClipCodes(vertices.processed[i].position, settings);
        *clipUnion |= vertexCodes;
        *clipIntersection &= vertexCodes;
    }
}

}  // namespace soft9
