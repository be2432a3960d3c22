#include "lightshop/lsp/line_index.h"

#include <algorithm>

namespace lightshop::lsp {
namespace {

// Bytes in the UTF-8 sequence that starts with `lead`; invalid lead bytes count as one.
uint32_t sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  if ((lead & 0xF8) == 0xF0) return 4;
  return 1;
}

bool is_continuation(unsigned char byte) {
  return (byte & 0xC0) == 0x80;
}

// Length of the valid sequence at `i` (1 for malformed bytes, so that every byte is accounted for).
uint32_t valid_length(std::string_view text, size_t i) {
  uint32_t n = sequence_length(static_cast<unsigned char>(text[i]));
  if (i + n > text.size()) return 1;
  for (uint32_t k = 1; k < n; ++k)
    if (!is_continuation(static_cast<unsigned char>(text[i + k]))) return 1;
  return n;
}

}  // namespace

uint32_t utf16_length(std::string_view utf8) {
  uint32_t units = 0;
  for (size_t i = 0; i < utf8.size();) {
    uint32_t n = valid_length(utf8, i);
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return units;
}

LineIndex::LineIndex(std::string_view text) : text_(text) {
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      line_starts_.push_back(static_cast<uint32_t>(i + 1));
    } else if (text[i] == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      line_starts_.push_back(static_cast<uint32_t>(i + 1));
    }
  }
}

uint32_t LineIndex::line_end(uint32_t line) const {
  uint32_t end =
      line + 1 < line_starts_.size() ? line_starts_[line + 1] : static_cast<uint32_t>(text_.size());
  uint32_t start = line_starts_[line];
  if (end > start && text_[end - 1] == '\n') --end;
  if (end > start && text_[end - 1] == '\r') --end;
  return end;
}

Position LineIndex::position(uint32_t offset) const {
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(text_.size()));
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  uint32_t line = static_cast<uint32_t>(it - line_starts_.begin()) - 1;
  uint32_t start = line_starts_[line];
  uint32_t limit = std::min(offset, line_end(line));
  uint32_t units = 0;
  for (uint32_t i = start; i < limit;) {
    uint32_t n = valid_length(text_, i);
    if (i + n > limit) break;
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return Position{line, units};
}

uint32_t LineIndex::offset(Position position) const {
  if (position.line >= line_starts_.size()) return static_cast<uint32_t>(text_.size());
  uint32_t i = line_starts_[position.line];
  uint32_t end = line_end(position.line);
  uint32_t units = 0;
  while (i < end) {
    uint32_t n = valid_length(text_, i);
    uint32_t w = n == 4 ? 2 : 1;
    if (units + w > position.character) break;
    units += w;
    i += n;
  }
  return std::min(i, end);
}

}  // namespace lightshop::lsp
