// Which lane registers a batch must clear before it runs (shader_ir.h,
// ShaderProgramData::zeroSlots). Registers not written yet read 0; clearing
// the whole lane file per batch cost more than most ops. A register needs
// clearing only when some component of it may be read (by an op or as an
// output) before every lane of that component was written in the batch.
//
// The analysis follows straight-line code only: programs with flow control,
// relative lane addressing or the ps_1_x texture-addressing ops (which read
// texcoord registers implicitly) clear the whole file, as before. Predicated
// ops count as reading their sources but not as writing. The analysis holds
// for full batches (every lane runs every op); a partial batch clears the
// whole file (RunShaderProgram), so its absent lanes read 0 as before.
#include "core/shader/shader_ir.h"

namespace soft9 {
namespace {

bool IsFlowControl(unsigned opcode) {
    switch (opcode) {
    case D3DSIO_IF: case D3DSIO_IFC: case D3DSIO_ELSE: case D3DSIO_ENDIF: case D3DSIO_REP: case D3DSIO_ENDREP:
    case D3DSIO_LOOP: case D3DSIO_ENDLOOP: case D3DSIO_BREAK: case D3DSIO_BREAKC: case D3DSIO_BREAKP:
    case D3DSIO_CALL: case D3DSIO_CALLNZ: case D3DSIO_RET: case D3DSIO_LABEL:
        return true;
    default:
        return false;
    }
}

// The components of r an op defines (the interpreter's *mask), for the ops
// this analysis knows; 0 (writes nothing, as far as it can tell) otherwise.
unsigned ResultMask(const IrOp& op) {
    switch (op.opcode) {
    case D3DSIO_MOV: case D3DSIO_MOVA: case D3DSIO_ADD: case D3DSIO_SUB: case D3DSIO_MUL: case D3DSIO_MAD:
    case D3DSIO_LRP: case D3DSIO_MIN: case D3DSIO_MAX: case D3DSIO_SLT: case D3DSIO_SGE: case D3DSIO_SGN:
    case D3DSIO_ABS: case D3DSIO_FRC: case D3DSIO_CMP: case D3DSIO_CND: case D3DSIO_DP3: case D3DSIO_DP4:
    case D3DSIO_DP2ADD: case D3DSIO_RCP: case D3DSIO_RSQ: case D3DSIO_LOG: case D3DSIO_LOGP: case D3DSIO_EXP:
    case D3DSIO_EXPP: case D3DSIO_POW: case D3DSIO_LIT: case D3DSIO_DST: case D3DSIO_NRM: case D3DSIO_DSX:
    case D3DSIO_DSY: case D3DSIO_TEX: case D3DSIO_TEXLDL: case D3DSIO_TEXLDD:
        return 0xF;
    case D3DSIO_M4x4: case D3DSIO_M4x3: case D3DSIO_M3x4: case D3DSIO_M3x3: case D3DSIO_M3x2:
        return op.sourceCount >= 1 ? ((1u << (op.sourceCount - 1u)) - 1u) & 0xF : 0;
    case D3DSIO_CRS:
        return 0x7;
    case D3DSIO_SINCOS:
        return 0x3;
    default:
        return 0;
    }
}

// The register components source `index` of op reads that can reach what
// the op writes: the swizzle's entries for the components the op uses
// (a stale component that only feeds a component nobody writes does not
// count). All four entries for ops not listed.
unsigned ComponentsRead(const IrOp& op, unsigned index) {
    const IrSource& s = op.src[index];
    unsigned used = 0xF;  // the source components the op uses
    switch (op.opcode) {
    case D3DSIO_MOV: case D3DSIO_ADD: case D3DSIO_SUB: case D3DSIO_MUL: case D3DSIO_MAD: case D3DSIO_LRP:
    case D3DSIO_MIN: case D3DSIO_MAX: case D3DSIO_SLT: case D3DSIO_SGE: case D3DSIO_SGN: case D3DSIO_ABS:
    case D3DSIO_FRC: case D3DSIO_CMP: case D3DSIO_CND:
        used = op.dst.mask;  // component c from component c
        break;
    case D3DSIO_DP3:
        used = 0x7;
        break;
    case D3DSIO_DP2ADD:
        used = index < 2 ? 0x3 : 0x8;  // src2: the replicated scalar, read as .w
        break;
    case D3DSIO_NRM:
        used = 0x7 | op.dst.mask;
        break;
    case D3DSIO_RCP: case D3DSIO_RSQ: case D3DSIO_EXP: case D3DSIO_LOG: case D3DSIO_LOGP: case D3DSIO_POW:
        used = 0x8;  // the scalar, read as .w (the last swizzle entry)
        break;
    default:
        break;
    }
    unsigned read = 0;
    for (unsigned c = 0; c < 4; ++c) {
        if ((used >> c) & 1) read |= 1u << (s.swizzle[c] & 3);
    }
    return read;
}

}  // namespace

void ComputeLaneInitialization(ShaderProgramData* p) {
    p->zeroSlots.clear();
    p->zeroAllLanes = true;
    if (p->ps1x) return;
    const unsigned n = p->laneRegisters;
    std::vector<uint8_t> written(n, 0);
    std::vector<bool> needsZero(n, false);
    const auto fill = [&](int slot, unsigned mask) {
        if (slot >= 0 && unsigned(slot) < n) written[size_t(slot)] |= uint8_t(mask);
    };
    const auto read = [&](int slot, unsigned mask) {
        if (slot >= 0 && unsigned(slot) < n && (mask & ~unsigned(written[size_t(slot)]))) needsZero[size_t(slot)] = true;
    };
    // What RunShaderProgram copies in before the program runs.
    for (size_t i = 0; i < p->inputSlots.size(); ++i) {
        fill(p->inputSlots[i].slot, p->inputSlots[i].mask);
        if (i < p->inputCopies.size()) fill(p->inputCopies[i].slot, p->inputSlots[i].mask);
    }
    if (p->io.version.pixel) {
        fill(p->positionSlot, 0x3);
        fill(p->faceSlot, 0xF);
        fill(p->depthSlot, 0x1);
    }
    const size_t count = p->ops.size();
    for (size_t i = 0; i < count;) {
        if (IsFlowControl(p->ops[i].opcode)) return;
        // A co-issued pair reads both ops' sources before either writes.
        const size_t pairEnd = i + 1 < count && p->ops[i + 1].coissue ? i + 2 : i + 1;
        for (size_t k = i; k < pairEnd; ++k) {
            const IrOp& op = p->ops[k];
            if (IsFlowControl(op.opcode)) return;
            for (unsigned s = 0; s < op.sourceCount && s < 5; ++s) {
                const IrSource& src = op.src[s];
                if (src.kind != IrSourceKind::Lane) continue;
                if (src.relative != IrRelative::None) return;
                read(src.index, ComponentsRead(op, s));
            }
        }
        for (size_t k = i; k < pairEnd; ++k) {
            const IrOp& op = p->ops[k];
            if (op.dst.kind != IrDestKind::Lane) continue;
            if (op.dst.relativeLoop) return;
            if (!op.predicated) fill(op.dst.index, op.dst.mask & ResultMask(op));
        }
        i = pairEnd;
    }
    // What RunShaderProgram copies out.
    for (const int slot : p->colorSlot) read(slot, 0xF);
    read(p->depthSlot, 0x1);
    for (const IrIoBinding& o : p->outputSlots) read(o.slot, 0xF);
    for (unsigned slot = 0; slot < n; ++slot) {
        if (needsZero[slot]) p->zeroSlots.push_back(uint16_t(slot));
    }
    p->zeroAllLanes = false;
}

}  // namespace soft9
