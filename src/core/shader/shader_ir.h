// The engine's form of a shader (docs/shader-engine-plan.md, piece 2): the
// instructions of a ParsedShader with every register reference resolved
// once, so that the interpreter (shader_interpreter.cpp) only indexes arrays.
//
// Registers that vary per lane (temporaries, inputs, outputs, texture
// registers, colour and depth outputs, vPos / vFace) live in one array of
// LaneVec4, the "lane file", each register type at its own base; only the
// registers the program names are given a slot. Constants are uniform and
// read from ShaderConstants (or the program's def / defi / defb) as one
// vec4 broadcast to the lanes. The address register a0, the loop counter aL
// and the predicate p0 have their own storage in the run.
//
// Flow control stays as instructions with precomputed jump targets
// (if -> its else / endif, loop / rep -> its endloop / endrep, call -> its
// label); the interpreter keeps the per-lane execution masks.
#pragma once

#include "core/shader/shader_program.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace soft9 {

// The per-lane register types and how many of each the lane file holds.
enum class LaneFile : uint8_t {
    Temp,        // r#
    Input,       // v#
    Texture,     // ps t# (ps_1_1-1_3: read / write; later versions: the texcoord inputs)
    TexCoordIn,  // ps_1_x / ps_2_x: the interpolated texcoords as they came in
    Output,      // vs_3_0 o#
    RastOut,     // vs < 3.0: oPos, oFog, oPts
    AttrOut,     // vs < 3.0: oD0, oD1
    TexCrdOut,   // vs < 3.0: oT#
    ColorOut,    // oC#
    DepthOut,    // oDepth
    Misc,        // vPos, vFace
    Count
};
constexpr unsigned kLaneFileCount = unsigned(LaneFile::Count);

struct LaneLayout {
    uint16_t base[kLaneFileCount] = {};
    uint16_t count[kLaneFileCount] = {};
    unsigned total = 0;
    // The lane slot of register `number` of `file`, or -1 when the layout
    // has none.
    int Slot(LaneFile file, unsigned number) const {
        const unsigned f = unsigned(file);
        return number < count[f] ? int(base[f] + number) : -1;
    }
};

enum class IrSourceKind : uint8_t {
    Lane,           // lane file [index] (+ aL when relative: v[aL + n] in ps_3_0)
    Constant,       // float constant `index`, uniform (def'd or the device file)
    ConstantRelative,  // float constant index + a0.comp or aL, per lane
    IntConstant,    // i#
    BoolConstant,   // b#
    Predicate,      // p0
    Zero,           // a register the engine does not hold (reads 0)
};

enum class IrRelative : uint8_t { None, Address, Loop };

struct IrSource {
    IrSourceKind kind = IrSourceKind::Zero;
    IrRelative relative = IrRelative::None;
    uint8_t relativeComponent = 0;  // a0 component for IrRelative::Address
    uint8_t swizzle[4] = {0, 1, 2, 3};
    uint32_t modifier = D3DSPSM_NONE;
    uint16_t index = 0;
    uint16_t limit = 0;  // Lane with aL: the registers of that type from `index - n` on (bounds)
    uint16_t base = 0;   // Lane with aL: the slot of register 0 of the type
    uint16_t number = 0;  // the register number as written (texture ops: stage / sampler)
};

enum class IrDestKind : uint8_t {
    None,     // not written (an unknown or read-only register)
    Lane,     // lane file [index] (o[aL + n] in vs_3_0 when relative)
    Address,  // a0
    Predicate,  // p0
};

struct IrDest {
    IrDestKind kind = IrDestKind::None;
    bool relativeLoop = false;
    uint8_t mask = 0xF;
    bool saturate = false;
    int8_t shift = 0;  // ps_1_x result shift: * 2^shift
    uint16_t index = 0;
    uint16_t base = 0, limit = 0;  // relative: slot of register 0, number of registers
    uint16_t number = 0;
};

struct IrOp {
    uint16_t opcode = D3DSIO_NOP;
    uint8_t controls = 0;    // comparison (ifc / breakc / setp), texld project / bias
    uint8_t sourceCount = 0;
    bool predicated = false;
    bool predicateNot = false;
    uint8_t predicateSwizzle[4] = {0, 1, 2, 3};
    bool coissue = false;    // runs with the previous op: both read before either writes
    IrDest dst;
    IrSource src[5];  // m4x4 and the like: src[1..] are the matrix rows
    uint32_t target = 0;     // flow control: the op jumped to
    uint8_t stage = 0;       // texture ops: the sampler / texture stage
    uint16_t texcoordSlot[3] = {0, 0, 0};  // ps_1_x: the lane slots of texcoord m, m+1, m+2 (pristine)
    uint16_t padSlot[2] = {0, 0};          // ps_1_x texm3x*: the pad registers' lane slots
};

// Where a batch's interface registers go in the lane file.
struct IrIoBinding {
    uint16_t slot = 0;   // lane file index
    bool scalar = false;  // oFog / oPts: one component (x)
    uint8_t mask = 0xF;   // inputs: the components the slot fills (packed semantics share a register)
};

struct ShaderProgramData {
    ShaderInterface io;
    LaneLayout layout;
    std::vector<IrOp> ops;
    unsigned laneRegisters = 0;  // size of the lane file
    // Inputs: ShaderBatch::inputs[i] -> lane slots (ps_1_x texcoords go to
    // the pristine copy and the t# register both).
    std::vector<IrIoBinding> inputSlots;
    std::vector<IrIoBinding> inputCopies;  // a second slot per input, or slot 0xFFFF
    std::vector<IrIoBinding> outputSlots;  // vertex outputs
    int colorSlot[4] = {-1, -1, -1, -1};
    int depthSlot = -1;
    int positionSlot = -1, faceSlot = -1;
    // def / defi / defb.
    std::vector<uint16_t> defFloatIndex;
    std::vector<std::array<float, 4>> defFloatValue;
    std::vector<int16_t> floatDefSlot;  // per constant number (up to kMaxFloatConstants): index into defFloatValue or -1
    bool intDefined[16] = {};
    int intValue[16][4] = {};
    bool boolDefined[16] = {};
    bool boolValue[16] = {};
    bool ps1x = false;        // value range clamp, constant clamp to [-1, 1]
    bool ps14 = false;
    unsigned maxCallDepth = 0;  // the deepest nesting of calls the program makes
    // The lane registers a batch clears before it runs (every one when
    // zeroAllLanes): those the program may read before writing them
    // (shader_lane_init.cpp).
    bool zeroAllLanes = true;
    std::vector<uint16_t> zeroSlots;
};

constexpr unsigned kMaxFloatConstants = 8192;
// Calls nest at most this deep (D3D9's largest is 4 levels plus the
// program's own).
constexpr unsigned kMaxShaderCallDepth = 8;  // c# with CONST2..CONST4 (vs_2_sw) fold into this range

// Builds the program data; false with *error when the program names
// something the engine cannot hold.
bool TranslateShader(const ParsedShader& shader, ShaderProgramData* out, std::string* error);

// Fills out->io, the interface (inputs, outputs, samplers) and the io bindings; part
// of TranslateShader (shader_interface.cpp).
bool ComputeShaderInterface(const ParsedShader& shader, ShaderProgramData* out, std::string* error);

// Fills zeroAllLanes / zeroSlots from the ops and io bindings; part of
// TranslateShader (shader_lane_init.cpp).
void ComputeLaneInitialization(ShaderProgramData* program);

// Runs the program over one batch (shader_interpreter.cpp); RunShader's body.
void RunShaderProgram(const ShaderProgramData& program, const ShaderConstants& constants,
                      const SamplerSetup* const* samplers, ShaderBatch* batch);

}  // namespace soft9
