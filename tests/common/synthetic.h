#pragma once
// A small synthetic light field for a test (lightfield::synthesize with its size spelled out).
// Header-only: only suites that link the light-field library include it.
#include <string>

#include "lightshop/lightfield/synth.h"

namespace lightshop::test_support {

// `cols` × `rows` views of `width` × `height` pixels of the synthetic scene `name`, with
// `samples`² samples per pixel (1: no antialiasing, exact edges).
inline lightfield::LightField synthetic(
    const std::string& name, int cols, int rows, int width, int height, int samples = 1,
    lightfield::Parameterization p = lightfield::Parameterization::two_plane) {
  lightfield::SynthOptions o;
  o.cols = cols;
  o.rows = rows;
  o.width = width;
  o.height = height;
  o.samples = samples;
  o.parameterization = p;
  return lightfield::synthesize(name, o);
}

}  // namespace lightshop::test_support
