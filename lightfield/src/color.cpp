#include "lightshop/lightfield/color.h"

#include <algorithm>
#include <array>
#include <cmath>

#define IMATH_HALF_NO_LOOKUP_TABLE
#include <Imath/half.h>

namespace lightshop::lightfield {

float srgb_to_linear(float c) {
  if (c <= 0.04045f) return c / 12.92f;
  return std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float c) {
  if (c <= 0.0031308f) return c * 12.92f;
  return 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

namespace {
const std::array<float, 256>& decode_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(srgb_to_linear(i / 255.0f));
    return t;
  }();
  return table;
}
}  // namespace

float srgb8_to_linear(std::uint8_t v) {
  return decode_table()[v];
}

std::uint8_t srgb8_from_linear(float linear) {
  if (!(linear > 0)) return 0;  // also NaN
  if (linear >= 1) return 255;
  float e = linear_to_srgb(linear) * 255.0f + 0.5f;
  return static_cast<std::uint8_t>(std::clamp(e, 0.0f, 255.0f));
}

Rgba decode_straight_srgb8(const std::uint8_t p[4]) {
  float a = p[3] / 255.0f;
  return {srgb8_to_linear(p[0]) * a, srgb8_to_linear(p[1]) * a, srgb8_to_linear(p[2]) * a, a};
}

void encode_premultiplied_srgb8(const Rgba& c, std::uint8_t out[4]) {
  out[0] = srgb8_from_linear(c.r);
  out[1] = srgb8_from_linear(c.g);
  out[2] = srgb8_from_linear(c.b);
  float a = std::clamp(c.a, 0.0f, 1.0f) * 255.0f + 0.5f;
  out[3] = static_cast<std::uint8_t>(a);
}

Rgba decode_premultiplied_srgb8(const std::uint8_t p[4]) {
  return {srgb8_to_linear(p[0]), srgb8_to_linear(p[1]), srgb8_to_linear(p[2]), p[3] / 255.0f};
}

void encode_straight_srgb8(const Rgba& c, std::uint8_t out[4]) {
  float a = std::clamp(c.a, 0.0f, 1.0f);
  if (a <= 0) {
    out[0] = out[1] = out[2] = out[3] = 0;
    return;
  }
  out[0] = srgb8_from_linear(c.r / a);
  out[1] = srgb8_from_linear(c.g / a);
  out[2] = srgb8_from_linear(c.b / a);
  out[3] = static_cast<std::uint8_t>(a * 255.0f + 0.5f);
}

float half_to_float(std::uint16_t h) {
  return imath_half_to_float(h);
}
std::uint16_t float_to_half(float f) {
  return imath_float_to_half(f);
}

}  // namespace lightshop::lightfield
