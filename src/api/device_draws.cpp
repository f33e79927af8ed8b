// The draw methods: DrawPrimitive, DrawIndexedPrimitive, DrawPrimitiveUP,
// DrawIndexedPrimitiveUP. Each validates, then runs the geometry stage
// (input assembly, fixed-function T&L, primitive assembly, clipping,
// viewport, culling; src/core/geometry) and hands the screen primitives on.
//
// Rules (D3D9 reference pages of the four methods, spec partB1 B1.15,
// B1.19):
//   - a known primitive type, PrimitiveCount <= D3DCAPS9::MaxPrimitiveCount;
//     PrimitiveCount 0 draws nothing and succeeds;
//   - a vertex declaration (SetVertexDeclaration or SetFVF) is set;
//   - no bound buffer the draw reads is locked ("DrawPrimitive calls will
//     not succeed with any outstanding lock count");
//   - DrawIndexedPrimitive needs an index buffer;
//   - the UP forms need vertex data and (indexed) index data of format
//     INDEX16 or INDEX32, and afterwards leave stream 0 and the indices
//     unbound ("After DrawPrimitiveUP, the stream 0 settings are
//     undefined... set to NULL"), as Windows does.
// Reads outside a buffer never happen: an index or start vertex past the
// end of a buffer reads zeros (vertex_fetch.h), an index range past the end
// of the index buffer reads indices that select no vertex.
// Draws outside BeginScene/EndScene are accepted: the reference says an
// application "must" bracket rendering but documents no error for it.
#include "api/device.h"
#include "api/draw_state.h"
#include "api/pixel_state.h"
#include "api/shader_draw_state.h"
#include "core/render/draw_renderer.h"
#include "core/geometry/primitive_assembly.h"
#include "core/geometry/screen_primitives.h"
#include "core/geometry/vertex_pipeline.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>

namespace soft9 {

namespace {

// Vertex index of each draw vertex: first + i.
std::vector<int64_t> SequentialVertices(uint64_t first, uint64_t count) {
    std::vector<int64_t> sequence(count);
    for (uint64_t i = 0; i < count; ++i) sequence[i] = int64_t(first + i);
    return sequence;
}

// The draw vertices base + index of `count` little-endian indices of
// `Width` bytes, as a random-access iterator, so that a vector is built
// straight from them (no fill of the whole vector first).
template <typename Index>
class IndexReader {
public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = int64_t;
    using difference_type = std::ptrdiff_t;
    using pointer = const int64_t*;
    using reference = int64_t;

    IndexReader(const uint8_t* at, int64_t base) : at_(at), base_(base) {}
    int64_t operator*() const {
        Index index;
        std::memcpy(&index, at_, sizeof index);
        return base_ + int64_t(index);
    }
    IndexReader& operator++() {
        at_ += sizeof(Index);
        return *this;
    }
    IndexReader operator++(int) {
        IndexReader before = *this;
        ++*this;
        return before;
    }
    IndexReader& operator--() {
        at_ -= sizeof(Index);
        return *this;
    }
    IndexReader& operator+=(difference_type n) {
        at_ += n * difference_type(sizeof(Index));
        return *this;
    }
    difference_type operator-(const IndexReader& other) const {
        return (at_ - other.at_) / difference_type(sizeof(Index));
    }
    bool operator==(const IndexReader& other) const { return at_ == other.at_; }
    bool operator!=(const IndexReader& other) const { return at_ != other.at_; }

private:
    const uint8_t* at_;
    int64_t base_;
};

// Vertex index of each draw vertex from an index list: base + index. An
// index position at or past `available` indices reads -1 (no vertex).
// Into *out, whose storage is reused.
void IndexedVertices(const uint8_t* indices, size_t available, bool index32, uint64_t start, uint64_t count,
                     int64_t base, std::vector<int64_t>* out) {
    // The positions inside the buffer first, read into the vector as it is
    // built, then -1 for the rest (past the index buffer's end).
    const uint64_t inside = start < available ? std::min<uint64_t>(count, available - start) : 0;
    std::vector<int64_t>& sequence = *out;
    sequence.clear();
    sequence.reserve(count);
    if (inside != 0 && index32) {
        const IndexReader<uint32_t> from(indices + start * 4, base);
        sequence.assign(from, IndexReader<uint32_t>(indices + (start + inside) * 4, base));
    } else if (inside != 0) {
        const IndexReader<uint16_t> from(indices + start * 2, base);
        sequence.assign(from, IndexReader<uint16_t>(indices + (start + inside) * 2, base));
    }
    sequence.resize(count, -1);
}

// The storage of the draws' vertex sequences, kept per thread for the next
// draw (a draw never runs inside another on the same thread): a large
// mesh's 24 MB of indices drawn every frame otherwise costs a fresh
// allocation, its page faults and the kernel's zeroing, every frame.
// Given back after a draw that uses less than a quarter of a large one.
class KeptSequence {
public:
    // Lends the kept storage to `sequence` (empty).
    explicit KeptSequence(std::vector<int64_t>* sequence) : sequence_(*sequence) { sequence_.swap(Storage()); }
    ~KeptSequence() {
        std::vector<int64_t>& storage = Storage();
        storage.swap(sequence_);
        constexpr size_t kKeptEntries = size_t{1} << 16;
        if (storage.capacity() > kKeptEntries && storage.size() * 4 < storage.capacity())
            std::vector<int64_t>().swap(storage);
    }
    KeptSequence(const KeptSequence&) = delete;
    KeptSequence& operator=(const KeptSequence&) = delete;

private:
    static std::vector<int64_t>& Storage() {
        thread_local std::vector<int64_t> storage;
        return storage;
    }
    std::vector<int64_t>& sequence_;
};

// What a draw works in, kept per thread and reused by the next draw on it
// (a draw never runs inside another on the same thread), so that a small
// draw allocates next to nothing. A large draw's storage is kept while the
// draws use a good part of it (the same large mesh drawn frame after frame:
// faulting its 200 MB in again every frame cost more CPU time than setting
// up its triangles, bench geometry_lit) and given back after a draw that
// uses less than a quarter of it.
struct DrawScratch {
    std::vector<AssembledPrimitive> primitives, drawn;
    DrawVertices vertices;
    ScreenPrimitives screen;
    ScreenVertexCache screenCache;

    void ReleaseIfLarge() {
        constexpr size_t kKeptVertices = 4096;
        if (vertices.processed.capacity() <= kKeptVertices && primitives.capacity() <= kKeptVertices &&
            screen.vertices.capacity() <= 3 * kKeptVertices)
            return;
        const bool wellUsed = vertices.processed.size() * 4 >= vertices.processed.capacity() &&
                              primitives.size() * 4 >= primitives.capacity() &&
                              screen.vertices.size() * 4 >= screen.vertices.capacity();
        if (wellUsed) return;
        *this = DrawScratch{};
    }
};

DrawScratch& ThreadDrawScratch() {
    thread_local DrawScratch scratch;
    return scratch;
}

}  // namespace

// A request reading the bound streams, whose storage `buffers` keeps.
Device::DrawRequest Device::BoundStreamsRequest(D3DPRIMITIVETYPE type, UINT primitiveCount, DrawBuffers* buffers) const {
    DrawRequest request;
    request.type = type;
    request.primitiveCount = primitiveCount;
    for (unsigned stream = 0; stream < kVertexStreams; ++stream)
        BindStreamView(stream, &buffers->vertexStorage[stream], &request.streams[stream]);
    return request;
}

bool Device::IsDrawable(D3DPRIMITIVETYPE type, UINT primitiveCount) const {
    if (!IsValidPrimitiveType(type)) return false;
    if (primitiveCount > Caps().MaxPrimitiveCount) return false;
    return vertexInput_.declaration.Get() != nullptr;
}

bool Device::AnyReadBufferLocked(bool indexed) const {
    const VertexDeclaration& declaration = *vertexInput_.declaration;
    for (UINT i = 0; i < declaration.ElementCount(); ++i) {
        const VertexBuffer* buffer = fixedFunction_.streams[declaration.Elements()[i].Stream].buffer.Get();
        if (buffer && buffer->IsLocked()) return true;
    }
    return indexed && fixedFunction_.indices && fixedFunction_.indices->IsLocked();
}

void Device::RunDraw(const DrawRequest& request) {
    if (IsLost()) return;  // lost: draws succeed and render nothing (device_loss.cpp)
    const VertexDeclaration& declaration = *vertexInput_.declaration;
    const DrawStateView state{renderStates_, fixedFunction_, textureStages_, viewport_, Caps()};

    FfVertexSetup setup;
    InputLayout layout = BuildFfInputLayout(declaration, &setup);
    BuildFfVertexSetup(state, declaration, &setup);

    // A vertex shader replaces fixed function unless the vertices are
    // pre-transformed (partE L7718: the shader is then not run).
    const ShaderProgram* vertexProgram =
        shaders_.vertexShader && !setup.pretransformed ? shaders_.vertexShader->Program().get() : nullptr;
    ShaderVertexSetup shaderSetup;
    std::unique_ptr<StageSampling[]> vertexSampling;
    if (vertexProgram) {
        layout = BuildShaderInputLayout(declaration, InterfaceOf(*vertexProgram));
        BuildShaderVertexSetup(state, *vertexProgram, &shaderSetup);
        shaderSetup.constants = VertexShaderConstants();
        vertexSampling = BuildVertexSampling(*vertexProgram, &shaderSetup);
    }
    const GeometrySettings settings = BuildGeometrySettings(state, setup.pretransformed, vertexProgram != nullptr);

    VertexSource source;
    source.layout = &layout;
    source.shader = vertexProgram ? &shaderSetup : nullptr;
    for (unsigned stream = 0; stream < kVertexStreams; ++stream) {
        source.streams[stream].view = request.streams[stream];
        const UINT frequency = fixedFunction_.streams[stream].frequency;
        if (request.instances > 0 && (frequency & D3DSTREAMSOURCE_INSTANCEDATA)) {
            source.streams[stream].instanceData = true;
            source.streams[stream].divider = frequency & ~UINT(D3DSTREAMSOURCE_INSTANCEDATA);
        }
    }

    DrawScratch& scratch = ThreadDrawScratch();
    std::vector<AssembledPrimitive>& primitives = scratch.primitives;
    AssemblePrimitives(request.type, request.primitiveCount, &primitives);
    const PrimitiveClass primitiveClass = ClassOf(request.type);

    const PixelPipelineSetup* const pixels = BuildPixelSetup();
    // Texture coordinates no pixel stage reads change no pixel: fixed
    // function computes only the sets up to the last one read. (The draw
    // observer of the tests sees every set.)
    if (pixels && !drawObserver_) {
        const uint32_t texCoordSlots = (pixels->layout.activeVaryings >> kVaryingTexCoord0) & 0xffu;
        const unsigned setsRead = texCoordSlots ? 32u - unsigned(__builtin_clz(texCoordSlots)) : 0u;
        setup.stageCount = std::min(setup.stageCount, setsRead);
    }

    const unsigned corners = primitiveClass == PrimitiveClass::kTriangle ? 3 : primitiveClass == PrimitiveClass::kLine ? 2 : 1;
    DrawVertices& vertices = scratch.vertices;
    ScreenPrimitives& screen = scratch.screen;
    ScreenVertexCache& screenCache = scratch.screenCache;
    // Large draws go to the screen and the pixels in parts of this many
    // primitives, so that their screen vertices and set-up triangles stay a
    // few MB instead of growing with the draw (a 1M-triangle draw would
    // hold about 2 GB at once). Each part is drawn whole before the next,
    // so every pixel still sees the primitives in submission order and the
    // image is the same. The draw observer (tests) sees the draw in one piece.
    const size_t partSize = drawObserver_ ? SIZE_MAX : size_t(8192);
    const uint32_t instances = request.instances > 0 ? request.instances : 1;
    for (uint32_t instance = 0; instance < instances; ++instance) {
        source.instance = instance;
        ProcessDrawVertices(source, setup, request.sequence, &vertices);
        // Usually every vertex is valid and the assembled list is drawn as is.
        const std::vector<AssembledPrimitive>* list = &primitives;
        if (std::find(vertices.valid.begin(), vertices.valid.end(), uint8_t(0)) != vertices.valid.end()) {
            scratch.drawn = primitives;
            DropPrimitivesWithInvalidVertices(vertices, &scratch.drawn, corners);
            list = &scratch.drawn;
        }
        const std::vector<AssembledPrimitive>& drawn = *list;
        screenCache.Reset();
        // Triangles drawn in pieces with solid fill (below) map every
        // processed vertex to the screen once, on the workers, and the
        // pieces name those vertices instead of copying them: in the same
        // pass as the clip codes.
        const bool piecewise = pixels && !drawObserver_ && primitiveClass == PrimitiveClass::kTriangle;
        const bool solid = pixels && pixels->fillMode != D3DFILL_POINT && pixels->fillMode != D3DFILL_WIREFRAME;
        const bool shareScreenVertices = piecewise && solid && drawn.size() > kScreenTrianglePiece;
        // The triangles' clip codes, once per processed vertex (on the
        // workers for a large draw); the clip status reads them too.
        if (shareScreenVertices) {
            PrepareScreenVertexCodesAndShared(vertices.processed.data(), vertices.processed.size(), settings,
                                              &screenCache);
        } else if (primitiveClass == PrimitiveClass::kTriangle) {
            PrepareScreenVertexCodes(vertices.processed.data(), vertices.processed.size(), settings, &screenCache);
        }
        if (!setup.pretransformed)
            AccumulateClipStatus(vertices, settings, screenCache.clipCodes.data(), screenCache.clipCodes.size(),
                                 &fixedFunction_.clipStatus.ClipUnion, &fixedFunction_.clipStatus.ClipIntersection);
        if (piecewise) {
            // Triangles are built into screen primitives piece by piece on
            // the workers, as they are set up and binned
            // (RenderScreenTrianglePieces): the same triangles in the same
            // order as the serial build below gives.
            const size_t pieces = (drawn.size() + kScreenTrianglePiece - 1) / kScreenTrianglePiece;
            RenderScreenTrianglePieces(unsigned(pieces), [&](unsigned piece, ScreenPrimitives* out) {
                const size_t first = size_t(piece) * kScreenTrianglePiece;
                BuildScreenTrianglePiece(vertices.processed.data(), vertices.processed.size(), vertices.order.data(),
                                         drawn.data() + first,
                                         std::min(kScreenTrianglePiece, drawn.size() - first), settings, screenCache,
                                         out);
            }, screenCache.shared.data(), *pixels);
            continue;
        }
        for (size_t first = 0; first == 0 || first < drawn.size(); first += partSize) {  // once when empty
            const size_t count = std::min(partSize, drawn.size() - first);
            BuildScreenPrimitives(vertices.processed.data(), vertices.processed.size(), vertices.order.data(),
                                  drawn.data() + first, count, primitiveClass, settings, &screen, &screenCache);
            if (drawObserver_) drawObserver_(screen);
            if (pixels) RenderScreenPrimitives(screen, *pixels);
        }
    }
    if (pixels) MarkRenderTargetTexturesStale();
    scratch.ReleaseIfLarge();
}

HRESULT STDMETHODCALLTYPE Device::DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex,
                                                UINT PrimitiveCount) {
    auto lock = Guard();
    if (!IsDrawable(PrimitiveType, PrimitiveCount) || AnyReadBufferLocked(false)) return D3DERR_INVALIDCALL;
    if (PrimitiveCount == 0) return D3D_OK;

    DrawBuffers buffers;
    DrawRequest request = BoundStreamsRequest(PrimitiveType, PrimitiveCount, &buffers);
    request.sequence = SequentialVertices(StartVertex, VertexCountFor(PrimitiveType, PrimitiveCount));
    RunDraw(request);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, INT BaseVertexIndex,
                                                       UINT /*MinVertexIndex*/, UINT /*NumVertices*/,
                                                       UINT startIndex, UINT primCount) {
    auto lock = Guard();
    if (!IsDrawable(PrimitiveType, primCount) || !fixedFunction_.indices || AnyReadBufferLocked(true))
        return D3DERR_INVALIDCALL;
    if (primCount == 0) return D3D_OK;

    // MinVertexIndex and NumVertices describe the vertex range the indices
    // use, for hardware that transforms ranges; soft9 processes exactly the
    // vertices the indices name, so they do not change the result.
    DrawBuffers buffers;
    DrawRequest request = BoundStreamsRequest(PrimitiveType, primCount, &buffers);
    const IndexBuffer& indices = *fixedFunction_.indices;
    buffers.indexStorage = indices.CurrentStorage();
    const KeptSequence kept(&request.sequence);
    IndexedVertices(buffers.indexStorage->Data(), indices.Size() / indices.IndexSize(),
                    indices.Format() == D3DFMT_INDEX32, startIndex, VertexCountFor(PrimitiveType, primCount),
                    BaseVertexIndex, &request.sequence);
    // Instancing ("Efficiently Drawing Multiple Instances of Geometry"):
    // stream 0 marked INDEXEDDATA with the instance count; only indexed
    // draws instance.
    const UINT frequency0 = fixedFunction_.streams[0].frequency;
    if (frequency0 & D3DSTREAMSOURCE_INDEXEDDATA) request.instances = frequency0 & ~UINT(D3DSTREAMSOURCE_INDEXEDDATA);
    RunDraw(request);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::DrawPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT PrimitiveCount,
                                                  const void* pVertexStreamZeroData, UINT VertexStreamZeroStride) {
    auto lock = Guard();
    if (!pVertexStreamZeroData || !IsDrawable(PrimitiveType, PrimitiveCount)) return D3DERR_INVALIDCALL;
    if (PrimitiveCount != 0) {
        const uint64_t vertexCount = VertexCountFor(PrimitiveType, PrimitiveCount);
        DrawRequest request;
        request.type = PrimitiveType;
        request.primitiveCount = PrimitiveCount;
        request.streams[0].data = static_cast<const uint8_t*>(pVertexStreamZeroData);
        request.streams[0].size = size_t(vertexCount * VertexStreamZeroStride);
        request.streams[0].stride = VertexStreamZeroStride;
        request.sequence = SequentialVertices(0, vertexCount);
        RunDraw(request);
    }
    UnbindStreamZero();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Device::DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE PrimitiveType, UINT MinVertexIndex,
                                                         UINT NumVertices, UINT PrimitiveCount,
                                                         const void* pIndexData, D3DFORMAT IndexDataFormat,
                                                         const void* pVertexStreamZeroData,
                                                         UINT VertexStreamZeroStride) {
    auto lock = Guard();
    if (!pIndexData || !pVertexStreamZeroData || !IsDrawable(PrimitiveType, PrimitiveCount) ||
        (IndexDataFormat != D3DFMT_INDEX16 && IndexDataFormat != D3DFMT_INDEX32))
        return D3DERR_INVALIDCALL;
    if (PrimitiveCount != 0) {
        const uint64_t indexCount = VertexCountFor(PrimitiveType, PrimitiveCount);
        DrawRequest request;
        request.type = PrimitiveType;
        request.primitiveCount = PrimitiveCount;
        // The application's array holds vertices 0 .. MinVertexIndex +
        // NumVertices - 1 (the vertices the indices may name); nothing
        // past that is read.
        request.streams[0].data = static_cast<const uint8_t*>(pVertexStreamZeroData);
        request.streams[0].size = size_t((uint64_t(MinVertexIndex) + NumVertices) * VertexStreamZeroStride);
        request.streams[0].stride = VertexStreamZeroStride;
        const KeptSequence kept(&request.sequence);
        IndexedVertices(static_cast<const uint8_t*>(pIndexData), size_t(indexCount),
                        IndexDataFormat == D3DFMT_INDEX32, 0, indexCount, 0, &request.sequence);
        RunDraw(request);
    }
    UnbindStreamZero();
    fixedFunction_.indices.Reset();
    return D3D_OK;
}

void Device::BindStreamView(unsigned stream, std::shared_ptr<BufferStorage>* keep, VertexStreamView* view) const {
    const StreamBinding& binding = fixedFunction_.streams[stream];
    *view = VertexStreamView{};
    if (!binding.buffer) return;
    *keep = binding.buffer->CurrentStorage();
    const size_t size = (*keep)->Size();
    if (binding.offset >= size) return;
    view->data = (*keep)->Data() + binding.offset;
    view->size = size - binding.offset;
    view->stride = binding.stride;
}

// The 256 entries of the current palette. Palettes SetPaletteEntries never
// set read as 0xFFFFFFFF (api-behaviour.md).
const PALETTEENTRY* Device::CurrentPaletteEntries() const {
    static const std::array<PALETTEENTRY, 256> kUnsetPalette = [] {
        std::array<PALETTEENTRY, 256> palette;
        palette.fill(PALETTEENTRY{0xff, 0xff, 0xff, 0xff});
        return palette;
    }();
    const auto found = palettes_.find(currentPalette_);
    return found != palettes_.end() ? found->second.data() : kUnsetPalette.data();
}

PixelPipelineSetup* Device::BuildPixelSetup() {
    Surface* targets[kMaxRenderTargets];
    for (unsigned i = 0; i < kMaxRenderTargets; ++i) targets[i] = renderTargets_[i].Get();
    TextureBase* textures[TextureStageState::kSamplerSlots];
    for (unsigned s = 0; s < TextureStageState::kSamplerSlots; ++s) {
        textures[s] = textures_[s].Get();
        if (textures[s]) textures[s]->RefreshStaleSubLevels();  // a rendered-to AUTOGENMIPMAP texture
    }
    PixelStateView state{renderStates_, textureStages_, fixedFunction_, viewport_, scissorRect_, targets,
                         depthStencil_.Get(), textures, CurrentPaletteEntries(), nullptr, {}};
    if (shaders_.pixelShader) {
        state.pixelShader = shaders_.pixelShader->Program().get();
        state.pixelConstants = PixelShaderConstants();
    }
    PixelPipelineSetup* const setup = BuildPixelPipelineSetup(state, &pixelSetup_);
    if (setup && occlusionQueriesBuilding_ > 0) setup->occlusionSamples = &occlusionSamples_;
    return setup;
}

// The constant files as the engine reads them (ShaderConstants): the
// device's arrays, the bump-environment states of the texture stages.
ShaderConstants Device::VertexShaderConstants() const {
    ShaderConstants constants;
    constants.f = shaders_.vertex.f;
    constants.fCount = shaders_.vertex.kFloatCount;
    constants.i = shaders_.vertex.i;
    constants.b = shaders_.vertex.b;
    return constants;
}

ShaderConstants Device::PixelShaderConstants() {
    for (unsigned s = 0; s < TextureStageState::kStages; ++s) {
        const auto& stage = textureStages_.stages[s];
        const D3DTEXTURESTAGESTATETYPE order[6] = {D3DTSS_BUMPENVMAT00, D3DTSS_BUMPENVMAT01, D3DTSS_BUMPENVMAT10,
                                                   D3DTSS_BUMPENVMAT11, D3DTSS_BUMPENVLSCALE, D3DTSS_BUMPENVLOFFSET};
        for (unsigned k = 0; k < 6; ++k) bumpEnvironment_[s][k] = RenderStateFloat(stage[order[k]]);
    }
    ShaderConstants constants;
    constants.f = shaders_.pixel.f;
    constants.fCount = shaders_.pixel.kFloatCount;
    constants.i = shaders_.pixel.i;
    constants.b = shaders_.pixel.b;
    constants.bumpEnvironment = bumpEnvironment_;
    constants.pixelShader1xMaxValue = Caps().PixelShader1xMaxValue;
    // ps_1_1-1_3 tex t# honours the stage's D3DTTFF_PROJECTED: divide by
    // the last coordinate counted (COUNT3: z, COUNT4: w; w without a count).
    for (unsigned s = 0; s < TextureStageState::kStages; ++s) {
        const DWORD flags = textureStages_.stages[s][D3DTSS_TEXTURETRANSFORMFLAGS];
        if (!(flags & D3DTTFF_PROJECTED)) continue;
        const DWORD count = flags & ~DWORD(D3DTTFF_PROJECTED);
        constants.ps1xProjectedComponent[s] = uint8_t(count >= 2 && count <= 4 ? count - 1 : 3);
    }
    return constants;
}

// Vertex texture fetch (vs_3_0 s0-s3 read D3DVERTEXTEXTURESAMPLER0-3):
// the samplings the program's samplers need, pointed to by setup.
std::unique_ptr<StageSampling[]> Device::BuildVertexSampling(const ShaderProgram& program, ShaderVertexSetup* setup) {
    const ShaderInterface& io = InterfaceOf(program);
    if (!(io.samplerMask & 0xFu)) return nullptr;
    auto sampling = std::make_unique<StageSampling[]>(4);
    TextureBase* textures[TextureStageState::kSamplerSlots];
    for (unsigned s = 0; s < TextureStageState::kSamplerSlots; ++s) textures[s] = textures_[s].Get();
    Surface* targets[kMaxRenderTargets] = {};
    const PixelStateView state{renderStates_, textureStages_, fixedFunction_, viewport_, scissorRect_, targets,
                               nullptr, textures, CurrentPaletteEntries(), nullptr, {}};
    for (unsigned s = 0; s < 4; ++s) {
        const int slot = TextureStageState::SamplerSlot(D3DVERTEXTEXTURESAMPLER0 + s);
        if (!((io.samplerMask >> s) & 1u) || !textures[slot]) continue;
        if (!TextureFitsSampler(io, s, *textures[slot])) continue;  // reads as unbound
        textures[slot]->RefreshStaleSubLevels();
        BuildSlotSampling(state, unsigned(slot), &sampling[s]);
        setup->samplers[s] = &sampling[s].sampler;
    }
    return sampling;
}

void Device::MarkRenderTargetTexturesStale() {
    for (const HoldPtr<Surface>& target : renderTargets_) {
        if (!target || !target->LevelOwner()) continue;
        UINT face = 0, level = 0;
        if (TextureBase* texture = TextureBase::OfLevel(*target, &face, &level); texture && level == 0)
            texture->MarkSubLevelsStale();
    }
}

void Device::UnbindStreamZero() {
    StreamBinding& stream = fixedFunction_.streams[0];
    stream.buffer.Reset();
    stream.offset = 0;
    stream.stride = 0;
}

}  // namespace soft9
