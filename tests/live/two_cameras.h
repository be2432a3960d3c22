#pragma once
// The scene the live tests share: two look-at cameras aimed at the origin, "main" from the z axis
// and "side" from the x axis; no light fields.
#include <string>

namespace live_test {

inline const std::string kTwoCameras = R"([[camera]]
name = "main"
eye = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 40.0

[[camera]]
name = "side"
eye = [3.0, 0.0, 0.0]
target = [0.0, 0.0, 0.0]
)";

}  // namespace live_test
