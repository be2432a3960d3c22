#pragma once
// What write.inc's writers share (shape.h): a field by its key, left out when an empty optional,
// null when an empty Nullable.
#include <nlohmann/json.hpp>

#include "lightshop/compiler/shape/shape.h"

namespace lightshop::shape {

template <class T>
void to_json(nlohmann::json& j, const Nullable<T>& v) {
  if (v.value)
    j = *v.value;
  else
    j = nullptr;
}

template <class T>
void write_field(nlohmann::json& j, const char* key, const T& value) {
  if constexpr (IsOptional<T>::value) {
    if (value) j[key] = *value;
  } else {
    j[key] = value;
  }
}

}  // namespace lightshop::shape
