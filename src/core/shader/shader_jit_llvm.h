// The IR to LLVM IR translation of the shader JIT (shader_jit_compiler.cpp),
// used by its runtime (shader_jit_runtime.cpp). Only in builds with LLVM.
#pragma once

#include "core/shader/shader_jit.h"

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include <memory>
#include <string>
#include <vector>

namespace soft9 {
namespace shader_jit {

// A module holding one function `name` of type ShaderJitEntry that runs the
// program (ShaderJitSupports must accept it) over one batch; *constants
// gets the table rows it reads. Null with *error on failure.
std::unique_ptr<llvm::Module> TranslateToLlvm(const ShaderProgramData& program, llvm::LLVMContext& context,
                                              const std::string& name, std::vector<ShaderJitConstant>* constants,
                                              std::string* error);

}  // namespace shader_jit
}  // namespace soft9
