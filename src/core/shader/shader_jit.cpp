// The JIT's entry points that do not need LLVM (shader_jit.h): whether it is
// on, which programs it takes, and running a routine over one batch. The
// LLVM side is shader_jit_runtime.cpp / shader_jit_compiler.cpp, built when
// CMake finds LLVM 15 (SOFT9_HAVE_SHADER_JIT).
#include "core/shader/shader_jit.h"

#include <cstdlib>
#include <cstring>

namespace soft9 {

bool ShaderJitBuiltIn() {
#if SOFT9_HAVE_SHADER_JIT
    return true;
#else
    return false;
#endif
}

bool ShaderJitEnabled() {
    static const bool enabled = [] {
        const char* env = std::getenv("SOFT9_SHADER_JIT");
        return ShaderJitBuiltIn() && !(env && std::strcmp(env, "0") == 0);
    }();
    return enabled;
}

namespace {

bool Refuse(std::string* why, const char* what) {
    if (why) *why = what;
    return false;
}

// The instructions of vs_1_1-3_0 and ps_2_0-3_0 but flow control,
// predication (setp) and texldd; the texture ops of pixel shaders and
// texldl.
bool SupportedOpcode(unsigned opcode, bool pixel) {
    switch (opcode) {
    case D3DSIO_TEX: case D3DSIO_TEXKILL: case D3DSIO_DSX: case D3DSIO_DSY:
        return pixel;
    case D3DSIO_SLT: case D3DSIO_SGE: case D3DSIO_SGN: case D3DSIO_LIT: case D3DSIO_DST: case D3DSIO_EXPP:
    case D3DSIO_LOGP: case D3DSIO_MOVA:
        return !pixel;
    case D3DSIO_NOP: case D3DSIO_DCL: case D3DSIO_DEF: case D3DSIO_DEFI: case D3DSIO_DEFB:
    case D3DSIO_MOV: case D3DSIO_ADD: case D3DSIO_SUB: case D3DSIO_MUL: case D3DSIO_MAD: case D3DSIO_LRP:
    case D3DSIO_MIN: case D3DSIO_MAX: case D3DSIO_ABS: case D3DSIO_FRC: case D3DSIO_CMP: case D3DSIO_DP3:
    case D3DSIO_DP4: case D3DSIO_DP2ADD: case D3DSIO_M4x4: case D3DSIO_M4x3: case D3DSIO_M3x4: case D3DSIO_M3x3:
    case D3DSIO_M3x2: case D3DSIO_RCP: case D3DSIO_RSQ: case D3DSIO_LOG: case D3DSIO_EXP:
    case D3DSIO_POW: case D3DSIO_NRM: case D3DSIO_CRS: case D3DSIO_SINCOS: case D3DSIO_TEXLDL:
        return true;
    default:
        return false;
    }
}

bool SupportedSource(const IrSource& s) {
    switch (s.kind) {
    case IrSourceKind::Lane:
        if (s.relative != IrRelative::None) return false;
        break;
    case IrSourceKind::Constant: case IrSourceKind::IntConstant: case IrSourceKind::BoolConstant:
    case IrSourceKind::Zero:
        break;
    case IrSourceKind::ConstantRelative:
        if (s.relative != IrRelative::Address) return false;  // aL: loops only
        break;
    default:
        return false;  // predicate reads
    }
    switch (s.modifier) {
    case D3DSPSM_NONE: case D3DSPSM_NEG: case D3DSPSM_ABS: case D3DSPSM_ABSNEG: return true;
    default: return false;  // the ps_1_x modifiers
    }
}

}  // namespace

bool ShaderJitSupports(const ShaderProgramData& p, std::string* why) {
    const bool pixel = p.io.version.pixel;
    if (pixel && (p.io.version.major < 2 || p.ps1x)) return Refuse(why, "ps_1_x runs in the interpreter");
    for (const IrOp& op : p.ops) {
        if (!SupportedOpcode(op.opcode, pixel))
            return Refuse(why, "an instruction the JIT does not compile (flow control?)");
        if (op.predicated) return Refuse(why, "predication");
        if (op.coissue) return Refuse(why, "co-issue");
        if (op.dst.kind == IrDestKind::Predicate) return Refuse(why, "p0 written");
        if (op.dst.relativeLoop) return Refuse(why, "relative destination");
        if (op.dst.shift) return Refuse(why, "result shift");
        for (unsigned i = 0; i < op.sourceCount && i < 5; ++i) {
            if (!SupportedSource(op.src[i])) return Refuse(why, "a source the JIT does not read");
        }
    }
    return true;
}

#if !SOFT9_HAVE_SHADER_JIT
std::unique_ptr<ShaderJitRoutine> CompileShaderJit(const ShaderProgramData&) { return nullptr; }
#endif

bool RunShaderJit(const ShaderJitRoutine& routine, const ShaderProgramData& p, const ShaderConstants& k,
                  const SamplerSetup* const* samplers, ShaderBatch* batch) {
    const bool pixel = p.io.version.pixel;
    if (!batch->inputs || (!pixel && !batch->outputs)) return false;
    // The constants the routine reads, as the interpreter's ConstantValue /
    // IntValue / BoolValue give them (def'd floats are in the code).
    constexpr size_t kLocalRows = 64;
    float local[kLocalRows][4];
    std::vector<float> heap;
    const auto scratch = [&](size_t rows) {
        if (rows <= kLocalRows) return &local[0][0];
        heap.resize(rows * 4);
        return heap.data();
    };
    static const int zero[4] = {0, 0, 0, 0};
    const float* table = &local[0][0];
    if (routine.floatRowsOnly) {
        // Indexed by c#: the file itself where it holds every c# read, else
        // those rows copied (0 past the file's end).
        if (k.f && routine.floatIndexEnd <= k.fCount) {
            table = &k.f[0][0];
        } else {
            float* rows = scratch(routine.floatIndexEnd);
            for (const ShaderJitConstant& c : routine.constants) {
                float* out = rows + 4 * size_t(c.index);
                if (k.f && c.index < k.fCount) std::memcpy(out, k.f[c.index], 4 * sizeof(float));
                else std::memset(out, 0, 4 * sizeof(float));
            }
            table = rows;
        }
    } else {
        float* rows = scratch(routine.constants.size());
        for (size_t r = 0; r < routine.constants.size(); ++r) {
            const ShaderJitConstant& c = routine.constants[r];
            float* out = rows + 4 * r;
            const unsigned n = c.index;
            switch (c.kind) {
            case ShaderJitConstant::Float:
                if (k.f && n < k.fCount) std::memcpy(out, k.f[n], 4 * sizeof(float));
                else std::memset(out, 0, 4 * sizeof(float));
                break;
            case ShaderJitConstant::Int: {
                const int* v = n >= 16 ? zero : (p.intDefined[n] ? p.intValue[n] : (k.i ? k.i[n] : zero));
                for (unsigned i = 0; i < 4; ++i) out[i] = float(v[i]);
                break;
            }
            case ShaderJitConstant::Bool: {
                const bool b = n < 16 && (p.boolDefined[n] ? p.boolValue[n] : (k.b ? k.b[n] != 0 : false));
                for (unsigned i = 0; i < 4; ++i) out[i] = b ? 1.0f : 0.0f;
                break;
            }
            }
        }
        table = rows;
    }
    ShaderJitArgs args;
    args.inputs = batch->inputs;
    args.position = &batch->position[0][0];
    args.face = batch->face;
    args.depth = batch->depth;
    args.color = batch->color;
    args.outputs = batch->outputs;
    args.constants = table;
    args.samplers = samplers;
    args.exec = batch->laneMask & ((1u << kShaderLanes) - 1);
    args.killed = 0;
    args.samplerCount = pixel ? 16 : 4;
    args.program = &p;
    args.constantFile = &k;
    routine.entry(&args);
    batch->killed = args.killed;
    return true;
}

}  // namespace soft9
