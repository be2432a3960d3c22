#pragma once
// A code editor widget for Dear ImGui 1.86, which has none with colours: an
// InputTextMultiline whose own text is transparent, with the text drawn over it in colour from
// highlight.h, problems underlined at their place (their message on hover), and a way to put the
// cursor at a byte offset (a click in the problem list).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "imgui.h"
#include "lightshop/live/highlight.h"
#include "lightshop/live/session.h"

namespace lightshop::live::ui {

struct EditorMark {
  uint32_t begin = 0, end = 0;
  bool error = true;
  std::string message;
};

struct EditorState {
  std::optional<uint32_t> jump;  // move the cursor there (and scroll to it)
  uint64_t seen_version = 0;     // the document version the widget last showed
  uint64_t styled_version = ~0ull;
  std::vector<Styled> styles;
  ImVec2 rect_min, rect_max;  // where the widget was drawn (screen pixels)
  bool active = false;        // has the keyboard
};

// Returns true when the user changed the text.
bool code_editor(const char* label, EditorDocument& doc, bool shader, const std::vector<EditorMark>& marks,
                 EditorState& state, ImVec2 size);

}  // namespace lightshop::live::ui
