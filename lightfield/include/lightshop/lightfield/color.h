#pragma once
// Colour conversions (docs/lightfield-format.md, "Colour and alpha"): 8-bit data is sRGB-encoded; arithmetic
// is linear and premultiplied.

#include <cstdint>

#include "lightshop/lightfield/types.h"

namespace lightshop::lightfield {

float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);
// Exact table of the 256 decoded 8-bit values.
float srgb8_to_linear(std::uint8_t v);
// Rounds linear_to_srgb to 8 bits; srgb8_from_linear(srgb8_to_linear(v)) == v for every v.
std::uint8_t srgb8_from_linear(float linear);

// Straight-alpha sRGB 8-bit pixel -> linear premultiplied.
Rgba decode_straight_srgb8(const std::uint8_t rgba[4]);
// Linear premultiplied -> the stored rgba8 form (sRGB-encoded premultiplied-in-linear).
void encode_premultiplied_srgb8(const Rgba& c, std::uint8_t out[4]);
// Stored rgba8 form -> linear premultiplied.
Rgba decode_premultiplied_srgb8(const std::uint8_t rgba[4]);
// Linear premultiplied -> straight-alpha sRGB 8-bit (for PNG/JPEG files).
void encode_straight_srgb8(const Rgba& c, std::uint8_t out[4]);

float half_to_float(std::uint16_t h);
std::uint16_t float_to_half(float f);

}  // namespace lightshop::lightfield
