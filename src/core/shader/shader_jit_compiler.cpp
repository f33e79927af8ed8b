// The IR to LLVM IR translation of the shader JIT (shader_jit_llvm.h).
//
// The program is straight-line (ShaderJitSupports), so every component of
// every lane register is an SSA value, a <16 x float> over the batch's
// lanes, held in a table while the ops are translated: the only memory the
// routine touches is its inputs, the constant table, its outputs and the
// buffers the thunks read and write. A register is loaded at its first read
// with the value the interpreter's lane file holds when it starts (the
// batch's inputs, vPos / vFace / the interpolated depth, else 0).
//
// Bit-identical to the interpreter: no fast-math flags, separate fmul and
// fadd (the runtime's target machine does not fuse them), the same order
// of operations as shader_arithmetic_ops.cpp / shader_texture_ops.cpp
// (each op below names its interpreter formula), selects for the
// comparisons written as the interpreter's ternaries, and the library
// maths and sampling through the thunks (shader_jit_thunks.h).
//
// Lanes outside the batch's lane mask: the interpreter never writes them,
// so they hold the register's starting value at the end; the routine
// computes every lane and selects the starting value for those lanes when
// it writes the outputs. Texture reads skip quads outside the mask (the
// sample thunk), texkill only counts lanes inside it.
#include "core/shader/shader_jit_llvm.h"

#include "core/shader/shader_jit_thunks.h"
#include "core/shader/shader_math.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/DerivedTypes.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/raw_ostream.h>

#include <array>
#include <cfloat>
#include <cstddef>
#include <cstring>
#include <limits>

namespace soft9 {
namespace shader_jit {
namespace {

using Vec4 = std::array<llvm::Value*, 4>;

class Translator {
public:
    Translator(const ShaderProgramData& p, llvm::LLVMContext& context, llvm::Module& module,
               std::vector<ShaderJitConstant>* constants)
        : p_(p), context_(context), module_(module), b_(context), constants_(*constants) {
        f32_ = llvm::Type::getFloatTy(context);
        i32_ = llvm::Type::getInt32Ty(context);
        i16_ = llvm::Type::getInt16Ty(context);
        i8_ = llvm::Type::getInt8Ty(context);
        ptr_ = llvm::PointerType::getUnqual(context);
        v16_ = llvm::FixedVectorType::get(f32_, kShaderLanes);
        mask16_ = llvm::FixedVectorType::get(llvm::Type::getInt1Ty(context), kShaderLanes);
    }

    bool Run(const std::string& name, std::string* error);

private:
    // Constants and memory.
    llvm::Value* Splat(float value) const {
        uint32_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        return SplatBits(bits);
    }
    llvm::Value* SplatBits(uint32_t bits) const {
        // From the bits, so that any def value (NaN payloads included) is kept.
        const llvm::APFloat f(llvm::APFloat::IEEEsingle(), llvm::APInt(32, bits));
        return llvm::ConstantVector::getSplat(llvm::ElementCount::getFixed(kShaderLanes),
                                              llvm::ConstantFP::get(context_, f));
    }
    llvm::Value* Zero() const { return llvm::Constant::getNullValue(v16_); }
    llvm::Value* BytePointer(llvm::Value* base, size_t offset) {
        return offset ? b_.CreateConstInBoundsGEP1_64(i8_, base, offset) : base;
    }
    llvm::Value* ArgPointer(size_t offset) {
        return b_.CreateAlignedLoad(ptr_, BytePointer(args_, offset), llvm::MaybeAlign(alignof(void*)));
    }
    llvm::Value* LoadLanes(llvm::Value* base, size_t offset) {
        return b_.CreateAlignedLoad(v16_, BytePointer(base, offset), llvm::MaybeAlign(4));
    }
    void StoreLanes(llvm::Value* v, llvm::Value* base, size_t offset) {
        b_.CreateAlignedStore(v, BytePointer(base, offset), llvm::MaybeAlign(4));
    }
    llvm::AllocaInst* Buffer(unsigned floats) {
        llvm::AllocaInst* a = b_.CreateAlloca(llvm::ArrayType::get(f32_, floats));
        a->setAlignment(llvm::Align(64));
        return a;
    }

    // Registers.
    llvm::Value* Initial(unsigned slot, unsigned c);
    llvm::Value* Read(unsigned slot, unsigned c) {
        if (slot >= p_.laneRegisters) return Zero();
        llvm::Value*& v = regs_[slot][c];
        if (!v) v = Initial(slot, c);
        return v;
    }
    llvm::Value* ConstantComponent(const IrSource& s, unsigned c);
    Vec4 Load(const IrSource& s);
    void Write(const IrOp& op, const Vec4& r, unsigned mask);

    // Arithmetic the way the interpreter writes it.
    llvm::Value* Fabs(llvm::Value* v) { return b_.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, v); }
    llvm::Value* Select(llvm::Value* cond, llvm::Value* a, llvm::Value* b) { return b_.CreateSelect(cond, a, b); }
    llvm::Value* Saturate(llvm::Value* x) {  // x > 0 ? (x < 1 ? x : 1) : 0
        return Select(b_.CreateFCmpOGT(x, Zero()), Select(b_.CreateFCmpOLT(x, Splat(1.0f)), x, Splat(1.0f)), Zero());
    }
    llvm::Value* Dot(const Vec4& a, const Vec4& b, unsigned n) {  // Dot: a0 b0, then += ac bc
        llvm::Value* sum = b_.CreateFMul(a[0], b[0]);
        for (unsigned c = 1; c < n; ++c) sum = b_.CreateFAdd(sum, b_.CreateFMul(a[c], b[c]));
        return sum;
    }
    llvm::Value* Thunk1(const char* name, llvm::Value* x);  // log2 / exp2 in place
    bool Arithmetic(const IrOp& op, const Vec4* s, Vec4& r, unsigned* mask);
    bool Texture(const IrOp& op, const Vec4* s, Vec4& r, unsigned* mask);
    Vec4 Sample(unsigned stage, const Vec4& coords, LodInput mode, llvm::Value* extra);
    llvm::FunctionCallee Callee(const char* name, llvm::FunctionType* type) {
        return module_.getOrInsertFunction(name, type);
    }

    const ShaderProgramData& p_;
    llvm::LLVMContext& context_;
    llvm::Module& module_;
    llvm::IRBuilder<> b_;
    std::vector<ShaderJitConstant>& constants_;
    llvm::Type *f32_, *i32_, *i16_, *i8_;
    llvm::PointerType* ptr_;
    llvm::FixedVectorType *v16_, *mask16_;
    llvm::Value* args_ = nullptr;
    llvm::Value* exec_ = nullptr;    // i32
    llvm::Value* killed_ = nullptr;  // <16 x i1>
    llvm::Value *inputs_ = nullptr, *position_ = nullptr, *face_ = nullptr, *depth_ = nullptr;
    llvm::Value* table_ = nullptr;
    llvm::AllocaInst *coords_ = nullptr, *extra_ = nullptr, *result_ = nullptr;
    std::vector<Vec4> regs_;
    bool floatOnly_ = true;  // no i# / b# source: the table is indexed by c# (ShaderJitRoutine::floatRowsOnly)
    Vec4 a0_;  // <16 x i32> per component, 0 until written
    llvm::AllocaInst* offsets_ = nullptr;  // [16 x i32] for the relative thunk
};

// The lane file as RunShaderProgram fills it before the interpreter runs:
// inputs (in order, each its components), then vPos, vFace, the depth;
// everything else 0 (registers the lane initialization does not clear are
// written before they are read).
llvm::Value* Translator::Initial(unsigned slot, unsigned c) {
    llvm::Value* v = nullptr;
    for (size_t i = 0; i < p_.inputSlots.size(); ++i) {
        const unsigned mask = p_.inputSlots[i].mask;
        const uint16_t slots[2] = {p_.inputSlots[i].slot, i < p_.inputCopies.size() ? p_.inputCopies[i].slot : uint16_t(0xFFFF)};
        for (const uint16_t s : slots) {
            if (s == slot && s < p_.laneRegisters && (mask & (1u << c)))
                v = LoadLanes(inputs_, i * sizeof(LaneVec4) + c * kShaderLanes * sizeof(float));
        }
    }
    if (p_.io.version.pixel) {
        if (p_.positionSlot == int(slot) && c < 2) v = LoadLanes(position_, c * kShaderLanes * sizeof(float));
        if (p_.faceSlot == int(slot)) v = LoadLanes(face_, 0);
        if (p_.depthSlot == int(slot) && c == 0) v = LoadLanes(depth_, 0);
    }
    return v ? v : Zero();
}

llvm::Value* Translator::ConstantComponent(const IrSource& s, unsigned c) {
    if (s.kind == IrSourceKind::Constant && s.index < p_.floatDefSlot.size() && p_.floatDefSlot[s.index] >= 0) {
        const float value = p_.defFloatValue[size_t(p_.floatDefSlot[s.index])][c];
        return Splat(value);
    }
    ShaderJitConstant k;
    k.kind = s.kind == IrSourceKind::Constant ? ShaderJitConstant::Float
             : s.kind == IrSourceKind::IntConstant ? ShaderJitConstant::Int
                                                   : ShaderJitConstant::Bool;
    k.index = s.index;
    size_t row = 0;
    while (row < constants_.size() && !(constants_[row].kind == k.kind && constants_[row].index == k.index)) ++row;
    if (row == constants_.size()) constants_.push_back(k);
    // Float constants only: the table is laid out as the constant file
    // (c[n] at row n), so that RunShaderJit can hand over the file itself.
    const size_t at = floatOnly_ ? size_t(s.index) : row;
    llvm::Value* scalar = b_.CreateAlignedLoad(f32_, BytePointer(table_, (at * 4 + c) * sizeof(float)), llvm::MaybeAlign(4));
    return b_.CreateVectorSplat(kShaderLanes, scalar);
}

// Interpreter::LoadInto + ApplyModifier for the sources the JIT takes.
Vec4 Translator::Load(const IrSource& s) {
    Vec4 out, relative;
    for (unsigned c = 0; c < 4; ++c) {
        const unsigned from = s.swizzle[c] & 3;
        switch (s.kind) {
        case IrSourceKind::Lane: out[c] = Read(s.index, from); break;
        case IrSourceKind::ConstantRelative:
            if (c == 0) {
                // The four components of c[index + a0.comp] per lane, into result_.
                b_.CreateAlignedStore(a0_[s.relativeComponent & 3], offsets_, llvm::MaybeAlign(4));
                b_.CreateCall(Callee("soft9_jit_constant_relative",
                                     llvm::FunctionType::get(b_.getVoidTy(), {ptr_, i32_, ptr_, ptr_}, false)),
                              {args_, b_.getInt32(s.index), offsets_, result_});
                for (unsigned k = 0; k < 4; ++k) relative[k] = LoadLanes(result_, k * kShaderLanes * sizeof(float));
            }
            out[c] = relative[from];
            break;
        case IrSourceKind::Constant: case IrSourceKind::IntConstant: case IrSourceKind::BoolConstant:
            out[c] = ConstantComponent(s, from);
            break;
        default: out[c] = Zero(); break;
        }
        switch (s.modifier) {
        case D3DSPSM_NEG: out[c] = b_.CreateFNeg(out[c]); break;
        case D3DSPSM_ABS: out[c] = Fabs(out[c]); break;
        case D3DSPSM_ABSNEG: out[c] = b_.CreateFNeg(Fabs(out[c])); break;
        default: break;
        }
    }
    return out;
}

// Interpreter::Write for lane and a0 destinations without predication,
// shift or relative index: _sat, then the written components (a0: rounded
// to the nearest, halves up, clamped to +-2^20, as sm::RoundToNearest).
void Translator::Write(const IrOp& op, const Vec4& r, unsigned mask) {
    const IrDest& d = op.dst;
    mask &= d.mask;
    if (d.kind == IrDestKind::Address) {
        const float limit = 1048576.0f;
        for (unsigned c = 0; c < 4; ++c) {
            if (!(mask & (1u << c))) continue;
            llvm::Value* x = d.saturate ? Saturate(r[c]) : r[c];
            llvm::Value* rounded = b_.CreateUnaryIntrinsic(llvm::Intrinsic::floor, b_.CreateFAdd(x, Splat(0.5f)));
            // !(r > -limit) (NaN too) -> -limit; r > limit -> limit: always
            // in range before the conversion.
            llvm::Value* clamped = Select(b_.CreateFCmpOGT(rounded, Splat(-limit)),
                                          Select(b_.CreateFCmpOGT(rounded, Splat(limit)), Splat(limit), rounded),
                                          Splat(-limit));
            a0_[c] = b_.CreateFPToSI(clamped, llvm::FixedVectorType::get(i32_, kShaderLanes));
        }
        return;
    }
    if (d.kind != IrDestKind::Lane || !mask || d.index >= p_.laneRegisters) return;
    for (unsigned c = 0; c < 4; ++c) {
        if (!(mask & (1u << c))) continue;
        regs_[d.index][c] = d.saturate ? Saturate(r[c]) : r[c];
    }
}

llvm::Value* Translator::Thunk1(const char* name, llvm::Value* x) {
    StoreLanes(x, extra_, 0);
    b_.CreateCall(Callee(name, llvm::FunctionType::get(b_.getVoidTy(), {ptr_}, false)), {extra_});
    return LoadLanes(extra_, 0);
}

// shader_arithmetic_ops.cpp, op by op.
bool Translator::Arithmetic(const IrOp& op, const Vec4* s, Vec4& r, unsigned* mask) {
    *mask = 0xF;
    const unsigned written = op.dst.mask;
    const auto perComponent = [&](auto f) {
        for (unsigned c = 0; c < 4; ++c) {
            if ((written >> c) & 1) r[c] = f(c);
        }
    };
    const auto replicate = [&](llvm::Value* v) { r = {v, v, v, v}; };
    const auto one = Splat(1.0f);
    switch (op.opcode) {
    case D3DSIO_MOV: case D3DSIO_MOVA: r = s[0]; return true;
    case D3DSIO_ADD: perComponent([&](unsigned c) { return b_.CreateFAdd(s[0][c], s[1][c]); }); return true;
    case D3DSIO_SUB: perComponent([&](unsigned c) { return b_.CreateFSub(s[0][c], s[1][c]); }); return true;
    case D3DSIO_MUL: perComponent([&](unsigned c) { return b_.CreateFMul(s[0][c], s[1][c]); }); return true;
    case D3DSIO_MAD:  // s0 * s1 + s2
        perComponent([&](unsigned c) { return b_.CreateFAdd(b_.CreateFMul(s[0][c], s[1][c]), s[2][c]); });
        return true;
    case D3DSIO_LRP:  // s0 * (s1 - s2) + s2
        perComponent([&](unsigned c) {
            return b_.CreateFAdd(b_.CreateFMul(s[0][c], b_.CreateFSub(s[1][c], s[2][c])), s[2][c]);
        });
        return true;
    case D3DSIO_MIN:  // s0 < s1 ? s0 : s1
        perComponent([&](unsigned c) { return Select(b_.CreateFCmpOLT(s[0][c], s[1][c]), s[0][c], s[1][c]); });
        return true;
    case D3DSIO_MAX:  // s0 >= s1 ? s0 : s1
        perComponent([&](unsigned c) { return Select(b_.CreateFCmpOGE(s[0][c], s[1][c]), s[0][c], s[1][c]); });
        return true;
    case D3DSIO_SLT:
        perComponent([&](unsigned c) { return Select(b_.CreateFCmpOLT(s[0][c], s[1][c]), one, Zero()); });
        return true;
    case D3DSIO_SGE:
        perComponent([&](unsigned c) { return Select(b_.CreateFCmpOGE(s[0][c], s[1][c]), one, Zero()); });
        return true;
    case D3DSIO_SGN:  // x > 0 ? 1 : (x < 0 ? -1 : 0)
        perComponent([&](unsigned c) {
            return Select(b_.CreateFCmpOGT(s[0][c], Zero()), one,
                          Select(b_.CreateFCmpOLT(s[0][c], Zero()), Splat(-1.0f), Zero()));
        });
        return true;
    case D3DSIO_ABS: perComponent([&](unsigned c) { return Fabs(s[0][c]); }); return true;
    case D3DSIO_FRC:  // x - floor(x)
        perComponent([&](unsigned c) {
            return b_.CreateFSub(s[0][c], b_.CreateUnaryIntrinsic(llvm::Intrinsic::floor, s[0][c]));
        });
        return true;
    case D3DSIO_CMP:  // s0 >= 0 ? s1 : s2
        perComponent([&](unsigned c) { return Select(b_.CreateFCmpOGE(s[0][c], Zero()), s[1][c], s[2][c]); });
        return true;
    case D3DSIO_DP3: replicate(Dot(s[0], s[1], 3)); return true;
    case D3DSIO_DP4: replicate(Dot(s[0], s[1], 4)); return true;
    case D3DSIO_DP2ADD:  // s0.x s1.x + s0.y s1.y + s2's scalar (w after the swizzle)
        replicate(b_.CreateFAdd(b_.CreateFAdd(b_.CreateFMul(s[0][0], s[1][0]), b_.CreateFMul(s[0][1], s[1][1])),
                                s[2][3]));
        return true;
    case D3DSIO_M4x4: case D3DSIO_M4x3: case D3DSIO_M3x4: case D3DSIO_M3x3: case D3DSIO_M3x2: {
        const unsigned n = op.opcode == D3DSIO_M4x4 || op.opcode == D3DSIO_M4x3 ? 4 : 3;
        const unsigned rows = op.sourceCount - 1u;
        for (unsigned row = 0; row < 4; ++row) r[row] = row < rows ? Dot(s[0], s[1 + row], n) : Zero();
        *mask = (1u << rows) - 1;
        return true;
    }
    case D3DSIO_RCP: {  // x == 0 ? +inf : 1 / x (x == 1 gives 1 either way)
        llvm::Value* x = s[0][3];
        replicate(Select(b_.CreateFCmpOEQ(x, Zero()), Splat(std::numeric_limits<float>::infinity()),
                         b_.CreateFDiv(one, x)));
        return true;
    }
    case D3DSIO_RSQ: {  // |x| == 0 ? +inf : 1 / sqrt(|x|)
        llvm::Value* v = Fabs(s[0][3]);
        replicate(Select(b_.CreateFCmpOEQ(v, Zero()), Splat(std::numeric_limits<float>::infinity()),
                         b_.CreateFDiv(one, b_.CreateUnaryIntrinsic(llvm::Intrinsic::sqrt, v))));
        return true;
    }
    case D3DSIO_LOG: replicate(Thunk1("soft9_jit_log2", s[0][3])); return true;
    case D3DSIO_EXP: replicate(Thunk1("soft9_jit_exp2", s[0][3])); return true;
    case D3DSIO_LOGP: replicate(Thunk1("soft9_jit_log2", s[0][3])); return true;
    case D3DSIO_EXPP:
        if (p_.io.version.major < 2) {
            // vs_1_1: (2^floor(x), x - floor(x), 2^x, 1).
            llvm::Value* x = s[0][3];
            llvm::Value* f = b_.CreateUnaryIntrinsic(llvm::Intrinsic::floor, x);
            r[0] = Thunk1("soft9_jit_exp2", f);
            r[1] = b_.CreateFSub(x, f);
            r[2] = Thunk1("soft9_jit_exp2", x);
            r[3] = one;
        } else {
            replicate(Thunk1("soft9_jit_exp2", s[0][3]));
        }
        return true;
    case D3DSIO_LIT: {
        // (1, x > 0 ? x : 0, x > 0 && y > 0 ? y^power : 0, 1), power = w
        // clamped to +-kLitMaxPower as std::min(k, std::max(-k, w)).
        llvm::Value *x = s[0][0], *y = s[0][1], *w = s[0][3];
        const float k = shader_math::kLitMaxPower;
        llvm::Value* low = Select(b_.CreateFCmpOLT(Splat(-k), w), w, Splat(-k));
        llvm::Value* power = Select(b_.CreateFCmpOLT(low, Splat(k)), low, Splat(k));
        StoreLanes(y, extra_, 0);
        StoreLanes(power, coords_, 0);
        b_.CreateCall(Callee("soft9_jit_lit_pow", llvm::FunctionType::get(b_.getVoidTy(), {ptr_, ptr_}, false)),
                      {extra_, coords_});
        llvm::Value* positive = b_.CreateFCmpOGT(x, Zero());
        r[0] = one;
        r[1] = Select(positive, x, Zero());
        r[2] = Select(b_.CreateAnd(positive, b_.CreateFCmpOGT(y, Zero())), LoadLanes(extra_, 0), Zero());
        r[3] = one;
        return true;
    }
    case D3DSIO_DST:  // (1, s0.y * s1.y, s0.z, s1.w)
        r[0] = one;
        r[1] = b_.CreateFMul(s[0][1], s[1][1]);
        r[2] = s[0][2];
        r[3] = s[1][3];
        return true;
    case D3DSIO_POW: {
        StoreLanes(s[0][3], extra_, 0);
        StoreLanes(s[1][3], coords_, 0);
        b_.CreateCall(Callee("soft9_jit_pow", llvm::FunctionType::get(b_.getVoidTy(), {ptr_, ptr_}, false)),
                      {extra_, coords_});
        replicate(LoadLanes(extra_, 0));
        return true;
    }
    case D3DSIO_NRM: {
        // f = x x + y y + z z; f == 0 ? FLT_MAX : 1 / sqrt(f); c * f.
        const Vec4& a = s[0];
        llvm::Value* f = b_.CreateFAdd(b_.CreateFAdd(b_.CreateFMul(a[0], a[0]), b_.CreateFMul(a[1], a[1])),
                                       b_.CreateFMul(a[2], a[2]));
        f = Select(b_.CreateFCmpOEQ(f, Zero()), Splat(FLT_MAX),
                   b_.CreateFDiv(one, b_.CreateUnaryIntrinsic(llvm::Intrinsic::sqrt, f)));
        perComponent([&](unsigned c) { return b_.CreateFMul(a[c], f); });
        return true;
    }
    case D3DSIO_CRS: {
        const Vec4 &a = s[0], &c = s[1];
        r[0] = b_.CreateFSub(b_.CreateFMul(a[1], c[2]), b_.CreateFMul(a[2], c[1]));
        r[1] = b_.CreateFSub(b_.CreateFMul(a[2], c[0]), b_.CreateFMul(a[0], c[2]));
        r[2] = b_.CreateFSub(b_.CreateFMul(a[0], c[1]), b_.CreateFMul(a[1], c[0]));
        r[3] = Zero();
        *mask = 0x7;
        return true;
    }
    case D3DSIO_SINCOS: {
        StoreLanes(s[0][3], extra_, 0);
        llvm::Value* sine = BytePointer(result_, kShaderLanes * sizeof(float));
        b_.CreateCall(Callee("soft9_jit_sincos", llvm::FunctionType::get(b_.getVoidTy(), {ptr_, ptr_, ptr_}, false)),
                      {extra_, result_, sine});
        r[0] = LoadLanes(result_, 0);
        r[1] = LoadLanes(sine, 0);
        r[2] = r[3] = Zero();
        *mask = 0x3;
        return true;
    }
    case D3DSIO_DSX: case D3DSIO_DSY: {
        // dsx: lanes 0, 1 get 1 - 0, lanes 2, 3 get 3 - 2; dsy: lanes 0, 2
        // get 2 - 0, lanes 1, 3 get 3 - 1 (per quad).
        const bool x = op.opcode == D3DSIO_DSX;
        const int hi[4] = {x ? 1 : 2, x ? 1 : 3, x ? 3 : 2, 3};
        const int lo[4] = {0, x ? 0 : 1, x ? 2 : 0, x ? 2 : 1};
        int high[kShaderLanes], low[kShaderLanes];
        for (unsigned l = 0; l < kShaderLanes; ++l) {
            high[l] = int(l & ~3u) + hi[l & 3];
            low[l] = int(l & ~3u) + lo[l & 3];
        }
        for (unsigned c = 0; c < 4; ++c)
            r[c] = b_.CreateFSub(b_.CreateShuffleVector(s[0][c], s[0][c], high),
                                 b_.CreateShuffleVector(s[0][c], s[0][c], low));
        return true;
    }
    default:
        return false;
    }
}

// Interpreter::Sample through the thunk.
Vec4 Translator::Sample(unsigned stage, const Vec4& coords, LodInput mode, llvm::Value* extra) {
    for (unsigned c = 0; c < 3; ++c) StoreLanes(coords[c], coords_, c * kShaderLanes * sizeof(float));
    llvm::Value* extraPointer = llvm::ConstantPointerNull::get(ptr_);
    if (extra) {
        StoreLanes(extra, extra_, 0);
        extraPointer = extra_;
    }
    llvm::FunctionType* type =
        llvm::FunctionType::get(b_.getVoidTy(), {ptr_, i32_, i32_, ptr_, ptr_, ptr_}, false);
    b_.CreateCall(Callee("soft9_jit_sample", type),
                  {args_, b_.getInt32(stage), b_.getInt32(uint32_t(mode)), coords_, extraPointer, result_});
    Vec4 out;
    for (unsigned c = 0; c < 4; ++c) out[c] = LoadLanes(result_, c * kShaderLanes * sizeof(float));
    return out;
}

// shader_texture_ops.cpp for ps_2_0 and later: texld / texldp / texldb,
// texldl, texkill.
bool Translator::Texture(const IrOp& op, const Vec4* s, Vec4& r, unsigned* mask) {
    *mask = 0xF;
    switch (op.opcode) {
    case D3DSIO_TEX:
        if (op.controls & (D3DSI_TEXLD_PROJECT >> D3DSP_OPCODESPECIFICCONTROL_SHIFT)) {
            Vec4 coords = s[0];
            for (unsigned c = 0; c < 3; ++c) coords[c] = b_.CreateFDiv(coords[c], coords[3]);
            r = Sample(op.stage, coords, LodInput::Implicit, nullptr);
        } else if (op.controls & (D3DSI_TEXLD_BIAS >> D3DSP_OPCODESPECIFICCONTROL_SHIFT)) {
            r = Sample(op.stage, s[0], LodInput::Bias, s[0][3]);
        } else {
            r = Sample(op.stage, s[0], LodInput::Implicit, nullptr);
        }
        return true;
    case D3DSIO_TEXLDL:
        r = Sample(op.stage, s[0], LodInput::Explicit, s[0][3]);
        return true;
    case D3DSIO_TEXKILL:  // any written component below 0
        for (unsigned c = 0; c < 4; ++c) {
            if (op.dst.mask & (1u << c)) killed_ = b_.CreateOr(killed_, b_.CreateFCmpOLT(s[0][c], Zero()));
        }
        return false;
    default:
        *mask = 0;
        return false;
    }
}

bool Translator::Run(const std::string& name, std::string* error) {
    llvm::FunctionType* type = llvm::FunctionType::get(b_.getVoidTy(), {ptr_}, false);
    llvm::Function* f = llvm::Function::Create(type, llvm::Function::ExternalLinkage, name, module_);
    f->addFnAttr(llvm::Attribute::NoUnwind);
    b_.SetInsertPoint(llvm::BasicBlock::Create(context_, "entry", f));
    args_ = f->getArg(0);
    coords_ = Buffer(4 * kShaderLanes);
    result_ = Buffer(4 * kShaderLanes);
    extra_ = Buffer(kShaderLanes);
    offsets_ = b_.CreateAlloca(llvm::ArrayType::get(i32_, kShaderLanes));
    offsets_->setAlignment(llvm::Align(64));
    {
        llvm::Value* zero = llvm::Constant::getNullValue(llvm::FixedVectorType::get(i32_, kShaderLanes));
        a0_ = {zero, zero, zero, zero};
    }
    inputs_ = ArgPointer(offsetof(ShaderJitArgs, inputs));
    position_ = ArgPointer(offsetof(ShaderJitArgs, position));
    face_ = ArgPointer(offsetof(ShaderJitArgs, face));
    depth_ = ArgPointer(offsetof(ShaderJitArgs, depth));
    table_ = ArgPointer(offsetof(ShaderJitArgs, constants));
    exec_ = b_.CreateAlignedLoad(i32_, BytePointer(args_, offsetof(ShaderJitArgs, exec)), llvm::MaybeAlign(4));
    killed_ = llvm::Constant::getNullValue(mask16_);
    regs_.assign(p_.laneRegisters, Vec4{nullptr, nullptr, nullptr, nullptr});
    for (const IrOp& op : p_.ops) {
        if (op.opcode == D3DSIO_NOP || op.opcode == D3DSIO_DCL || op.opcode == D3DSIO_DEF ||
            op.opcode == D3DSIO_DEFI || op.opcode == D3DSIO_DEFB)
            continue;  // not translated (below)
        for (unsigned i = 0; i < op.sourceCount && i < 5; ++i) {
            if (op.src[i].kind == IrSourceKind::IntConstant || op.src[i].kind == IrSourceKind::BoolConstant)
                floatOnly_ = false;
        }
    }

    for (const IrOp& op : p_.ops) {
        switch (op.opcode) {
        case D3DSIO_NOP: case D3DSIO_DCL: case D3DSIO_DEF: case D3DSIO_DEFI: case D3DSIO_DEFB: continue;
        default: break;
        }
        Vec4 s[5];
        for (unsigned i = 0; i < op.sourceCount && i < 5; ++i) s[i] = Load(op.src[i]);
        for (unsigned i = op.sourceCount; i < 5; ++i) s[i] = {Zero(), Zero(), Zero(), Zero()};
        Vec4 r = {Zero(), Zero(), Zero(), Zero()};
        unsigned mask = 0;
        const bool texture = op.opcode == D3DSIO_TEX || op.opcode == D3DSIO_TEXLDL || op.opcode == D3DSIO_TEXKILL;
        const bool writes = texture ? Texture(op, s, r, &mask) : Arithmetic(op, s, r, &mask);
        if (!texture && !writes) {
            *error = "an op the translation does not know";
            return false;
        }
        if (writes) Write(op, r, mask);
    }

    // The outputs, as RunShaderProgram copies them out of the lane file,
    // lanes outside the mask at their starting value.
    llvm::Value* running = b_.CreateBitCast(b_.CreateTrunc(exec_, i16_), mask16_);
    llvm::Value* color = ArgPointer(offsetof(ShaderJitArgs, color));
    for (unsigned t = 0; t < 4 && p_.io.version.pixel; ++t) {
        if (p_.colorSlot[t] < 0) continue;
        const unsigned slot = unsigned(p_.colorSlot[t]);
        for (unsigned c = 0; c < 4; ++c) {
            llvm::Value* v = slot < p_.laneRegisters ? Select(running, Read(slot, c), Initial(slot, c)) : Zero();
            StoreLanes(v, color, (t * 4 + c) * kShaderLanes * sizeof(float));
        }
    }
    if (!p_.io.version.pixel) {
        llvm::Value* outputs = ArgPointer(offsetof(ShaderJitArgs, outputs));
        for (size_t i = 0; i < p_.outputSlots.size(); ++i) {
            const unsigned slot = p_.outputSlots[i].slot;
            for (unsigned c = 0; c < 4; ++c) {
                llvm::Value* v = slot < p_.laneRegisters ? Select(running, Read(slot, c), Initial(slot, c)) : Zero();
                StoreLanes(v, outputs, (i * 4 + c) * kShaderLanes * sizeof(float));
            }
        }
    }
    if (p_.io.version.pixel && p_.io.writesDepth && p_.depthSlot >= 0) {
        const unsigned slot = unsigned(p_.depthSlot);
        llvm::Value* v = slot < p_.laneRegisters ? Select(running, Read(slot, 0), Initial(slot, 0)) : Zero();
        StoreLanes(v, depth_, 0);
    }
    llvm::Value* killed = b_.CreateAnd(b_.CreateZExt(b_.CreateBitCast(killed_, i16_), i32_), exec_);
    b_.CreateAlignedStore(killed, BytePointer(args_, offsetof(ShaderJitArgs, killed)), llvm::MaybeAlign(4));
    b_.CreateRetVoid();

    // The runtime tells the table's layout from the rows (floatRowsOnly):
    // they must say what the loads above assumed.
    bool floatRows = true;
    for (const ShaderJitConstant& k : constants_) floatRows = floatRows && k.kind == ShaderJitConstant::Float;
    if (floatOnly_ && !floatRows) {
        *error = "an i# / b# row in a table indexed by c#";
        return false;
    }
    if (!floatOnly_ && floatRows) constants_.push_back({ShaderJitConstant::Int, 0});

    std::string message;
    llvm::raw_string_ostream stream(message);
    if (llvm::verifyFunction(*f, &stream)) {
        *error = "the translation made invalid IR: " + stream.str();
        return false;
    }
    return true;
}

}  // namespace

std::unique_ptr<llvm::Module> TranslateToLlvm(const ShaderProgramData& program, llvm::LLVMContext& context,
                                              const std::string& name, std::vector<ShaderJitConstant>* constants,
                                              std::string* error) {
    std::string why;
    if (!ShaderJitSupports(program, &why)) {
        *error = why;
        return nullptr;
    }
    auto module = std::make_unique<llvm::Module>(name, context);
    constants->clear();
    Translator translator(program, context, *module, constants);
    if (!translator.Run(name, error)) return nullptr;
    return module;
}

}  // namespace shader_jit
}  // namespace soft9
