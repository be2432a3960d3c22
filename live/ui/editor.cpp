#include "editor.h"

#include <algorithm>

#include "imgui_internal.h"
#include "imgui_stdlib.h"

namespace lightshop::live::ui {
namespace {

ImU32 colour(Style s) {
  switch (s) {
    case Style::Comment:
      return IM_COL32(106, 153, 85, 255);
    case Style::Keyword:
      return IM_COL32(197, 134, 192, 255);
    case Style::Type:
      return IM_COL32(78, 201, 176, 255);
    case Style::Number:
      return IM_COL32(181, 206, 168, 255);
    case Style::String:
      return IM_COL32(206, 145, 120, 255);
    case Style::Builtin:
      return IM_COL32(220, 220, 170, 255);
    case Style::Punctuation:
      return IM_COL32(180, 180, 180, 255);
    case Style::Error:
      return IM_COL32(244, 71, 71, 255);
    case Style::Header:
      return IM_COL32(86, 156, 214, 255);
    case Style::Key:
      return IM_COL32(156, 220, 254, 255);
    case Style::Plain:
      break;
  }
  return IM_COL32(212, 212, 212, 255);
}

uint32_t byte_offset(const ImGuiInputTextState& s, int chars) {
  chars = std::clamp(chars, 0, s.CurLenW);
  return static_cast<uint32_t>(ImTextCountUtf8BytesFromStr(s.TextW.Data, s.TextW.Data + chars));
}

}  // namespace

bool code_editor(const char* label, EditorDocument& doc, bool shader, const std::vector<EditorMark>& marks,
                 EditorState& state, ImVec2 size) {
  ImGuiWindow* parent = ImGui::GetCurrentWindow();
  const ImGuiID id = parent->GetID(label);
  // Text replaced from outside (a reload, saved parameters): the widget drops its own copy.
  if (doc.version != state.seen_version && ImGui::GetActiveID() == id) ImGui::ClearActiveID();
  if (state.jump && ImGui::GetActiveID() != id) ImGui::SetKeyboardFocusHere(0);

  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(0, 0, 0, 0));
  ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(30, 30, 30, 255));
  bool changed = ImGui::InputTextMultiline(label, &doc.text, size, ImGuiInputTextFlags_AllowTabInput);
  ImGui::PopStyleColor(2);
  state.rect_min = ImGui::GetItemRectMin();
  state.rect_max = ImGui::GetItemRectMax();
  state.active = ImGui::GetActiveID() == id;
  state.seen_version = doc.version;  // the caller reports a change to the session, which counts it

  ImGuiInputTextState* input = ImGui::GetInputTextState(id);
  if (state.jump && input && state.active) {
    // The cursor counts characters; the jump is a byte offset.
    uint32_t target = std::min<uint32_t>(*state.jump, static_cast<uint32_t>(doc.text.size()));
    int chars = ImTextCountCharsFromUtf8(doc.text.c_str(), doc.text.c_str() + target);
    input->Stb.cursor = input->Stb.select_start = input->Stb.select_end = chars;
    input->CursorFollow = true;
    input->CursorAnimReset();
    state.jump.reset();
  }

  ImGuiWindow* child = nullptr;
  for (ImGuiWindow* w : parent->DC.ChildWindows)
    if (w->ChildId == id) child = w;
  if (!child) return changed;

  if (state.styled_version != doc.version) {
    state.styles = shader ? highlight_shader(doc.text) : highlight_toml(doc.text);
    state.styled_version = doc.version;
  }

  const std::string& text = doc.text;
  ImFont* font = ImGui::GetFont();
  const float font_size = ImGui::GetFontSize(), line_height = font_size;
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImVec2 origin(child->Pos.x + style.FramePadding.x - child->Scroll.x,
                      child->Pos.y + style.FramePadding.y - child->Scroll.y);
  ImDrawList* draw = child->DrawList;
  draw->PushClipRect(child->InnerClipRect.Min, child->InnerClipRect.Max, true);

  // Line starts, then only the visible lines are drawn.
  std::vector<uint32_t> starts = {0};
  for (uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  const int first = std::max(0, static_cast<int>((child->Scroll.y - style.FramePadding.y) / line_height) - 1);
  const int last = std::min(static_cast<int>(starts.size()) - 1,
                            first + static_cast<int>(child->Size.y / line_height) + 2);
  auto x_of = [&](uint32_t line_begin, uint32_t offset) {
    return font->CalcTextSizeA(font_size, FLT_MAX, 0.0f, text.c_str() + line_begin, text.c_str() + offset).x;
  };
  auto line_end = [&](int line) {
    uint32_t e = line + 1 < static_cast<int>(starts.size()) ? starts[static_cast<size_t>(line) + 1] - 1
                                                            : static_cast<uint32_t>(text.size());
    return std::max(e, starts[static_cast<size_t>(line)]);
  };
  size_t run = 0;
  for (int line = first; line <= last; ++line) {
    const uint32_t b = starts[static_cast<size_t>(line)], e = line_end(line);
    const float y = origin.y + static_cast<float>(line) * line_height;
    while (run < state.styles.size() && state.styles[run].end <= b) ++run;
    uint32_t at = b;
    size_t r = run;
    while (at < e) {
      while (r < state.styles.size() && state.styles[r].end <= at) ++r;
      uint32_t next = e;
      Style st = Style::Plain;
      if (r < state.styles.size() && state.styles[r].begin <= at) {
        next = std::min(e, state.styles[r].end);
        st = state.styles[r].style;
      } else if (r < state.styles.size()) {
        next = std::min(e, state.styles[r].begin);
      }
      if (next <= at) next = e;
      draw->AddText(font, font_size, ImVec2(origin.x + x_of(b, at), y), colour(st), text.c_str() + at,
                    text.c_str() + next);
      at = next;
    }
  }

  // Problems: a squiggle under their place, the message on hover.
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const bool hovered = ImGui::IsItemHovered();
  for (const EditorMark& m : marks) {
    uint32_t begin = std::min<uint32_t>(m.begin, static_cast<uint32_t>(text.size()));
    uint32_t end = std::min<uint32_t>(std::max(m.end, begin + 1), static_cast<uint32_t>(text.size()));
    int line = static_cast<int>(std::upper_bound(starts.begin(), starts.end(), begin) - starts.begin()) - 1;
    for (; line < static_cast<int>(starts.size()) &&
           starts[static_cast<size_t>(line)] <= std::max(begin, end - 1);
         ++line) {
      const uint32_t lb = starts[static_cast<size_t>(line)], le = line_end(line);
      const uint32_t sb = std::max(begin, lb), se = std::min(end, le);
      float x0 = origin.x + x_of(lb, sb), x1 = origin.x + x_of(lb, se);
      if (x1 - x0 < 6) x1 = x0 + 6;  // an empty place (end of line, end of file) is still visible
      const float y0 = origin.y + static_cast<float>(line) * line_height, y1 = y0 + line_height;
      const ImU32 c = m.error ? IM_COL32(255, 60, 60, 255) : IM_COL32(230, 190, 40, 255);
      for (float x = x0; x < x1; x += 4) {
        draw->AddLine(ImVec2(x, y1 - 1), ImVec2(std::min(x + 2, x1), y1 - 3), c, 1.0f);
        draw->AddLine(ImVec2(std::min(x + 2, x1), y1 - 3), ImVec2(std::min(x + 4, x1), y1 - 1), c, 1.0f);
      }
      if (hovered && mouse.x >= x0 && mouse.x <= x1 && mouse.y >= y0 && mouse.y <= y1)
        ImGui::SetTooltip("%s", m.message.c_str());
    }
  }

  // The cursor: the widget's own is drawn in the (transparent) text colour.
  if (input && state.active) {
    const float blink = input->CursorAnim;
    const bool visible =
        !ImGui::GetIO().ConfigInputTextCursorBlink || blink <= 0.0f || ImFmod(blink, 1.20f) <= 0.80f;
    uint32_t at =
        std::min<uint32_t>(byte_offset(*input, input->Stb.cursor), static_cast<uint32_t>(text.size()));
    int line = static_cast<int>(std::upper_bound(starts.begin(), starts.end(), at) - starts.begin()) - 1;
    float x = origin.x + x_of(starts[static_cast<size_t>(line)], at),
          y = origin.y + static_cast<float>(line) * line_height;
    if (visible)
      draw->AddLine(ImVec2(x, y), ImVec2(x, y + line_height - 1), IM_COL32(255, 255, 255, 255), 1.0f);
  }
  draw->PopClipRect();
  return changed;
}

}  // namespace lightshop::live::ui
