// An import belongs at file scope (docs/language.md, "Imports"): inside a function it is refused,
// and nothing is read.
LtColor main(LtVec2 p) {
  import "focus.lsl"; //~ error[E0703]@3: `import` is allowed only at file scope, outside every function; move it to the top of the file
  return LtVec4(1.0);
}
