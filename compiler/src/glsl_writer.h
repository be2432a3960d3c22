#pragma once
// The GLSL writer: the only part of LightShop that prints GLSL. Input: a checked program.
#include <string>

#include "checker.h"
#include "write/names.h"

namespace lightshop::compiler {

struct WriterOutput {
  std::string text;
  std::vector<Span> loops;  // every loop statement written, by its status index
  // Target::SpirV: the explicit locations and bindings the text was given (ProgramInterface).
  std::map<std::string, int> spirv_locations, spirv_bindings;
};

// Writes for options.target, with `#line` directives when options.line_directives, each light
// field sampled as options.lightfield_layouts says. Changes nothing in `program`.
// `files` are the program's files, its own first: the `#line` source string of files[i] is i + 1.
WriterOutput write_glsl(const Module& module, const CheckedProgram& program, const GlslNames& names,
                        const SourceManager& sources, const std::vector<FileId>& files,
                        const CompileOptions& options);

// What a runtime binds for the checked program (uniforms, scene objects, light fields and
// layouts, frame inputs, loops): a product of checking and naming, made without printing.
ProgramInterface program_interface(const CheckedProgram& program, const GlslNames& names,
                                   const CompileOptions& options);

// The light fields the program's calls read: those of ray tables (`warp`) or of colours
// (library.def `holds`), every one of the scene's for a run-time id.
std::set<int> lightfield_ids(const CheckedProgram& program, bool warp);
// The light fields a function reading `use` serves (Depth: those whose depth texture is declared).
std::set<int> lightfield_ids(const CheckedProgram& program, LightFieldUse use);

}  // namespace lightshop::compiler
