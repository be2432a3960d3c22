// The window's key queue (live/ui/key_queue.h) against Dear ImGui's own text widget, with no
// window: a burst of keys applied through the queue in one frame's passes gives the text that the
// same keys give when each one has a frame to itself, as at 60 frames a second with a slow typist.
#include "key_queue.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "imgui.h"
#include "imgui_stdlib.h"

namespace {

using lightshop::live::ui::KeyEvent;
using lightshop::live::ui::KeyQueue;

// A Dear ImGui context with a multiline text widget that has the keyboard, mapped as the GLFW
// backend maps keys.
class Editor {
 public:
  explicit Editor(std::string text) : text_(std::move(text)) {
    previous_ = ImGui::GetCurrentContext();
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);  // CreateContext makes only the first one current
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    io.KeyRepeatDelay = 1e6f;  // as the window sets it: repeats are the window system's
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    const int map[][2] = {{ImGuiKey_Tab, GLFW_KEY_TAB},
                          {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
                          {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
                          {ImGuiKey_UpArrow, GLFW_KEY_UP},
                          {ImGuiKey_DownArrow, GLFW_KEY_DOWN},
                          {ImGuiKey_Home, GLFW_KEY_HOME},
                          {ImGuiKey_End, GLFW_KEY_END},
                          {ImGuiKey_Delete, GLFW_KEY_DELETE},
                          {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
                          {ImGuiKey_Enter, GLFW_KEY_ENTER},
                          {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
                          {ImGuiKey_A, GLFW_KEY_A},
                          {ImGuiKey_C, GLFW_KEY_C},
                          {ImGuiKey_V, GLFW_KEY_V},
                          {ImGuiKey_X, GLFW_KEY_X},
                          {ImGuiKey_Y, GLFW_KEY_Y},
                          {ImGuiKey_Z, GLFW_KEY_Z}};
    for (const auto& m : map) io.KeyMap[m[0]] = m[1];
    // Two frames: the widget takes the keyboard, then its cursor goes to the end.
    frame(true);
    frame(false);
    io.KeysDown[GLFW_KEY_LEFT_CONTROL] = true;
    io.KeyCtrl = true;
    frame(false);
    io.KeysDown[GLFW_KEY_END] = true;
    frame(false);
    io.KeysDown[GLFW_KEY_END] = io.KeysDown[GLFW_KEY_LEFT_CONTROL] = io.KeyCtrl = false;
    frame(false);
  }
  ~Editor() {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous_);
  }

  // One UI pass over the widget.
  void frame(bool focus) {
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60;
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(800, 600));
    ImGui::Begin("editor");
    if (focus) ImGui::SetKeyboardFocusHere(0);
    ImGui::InputTextMultiline("##text", &text_, ImVec2(780, 560), ImGuiInputTextFlags_AllowTabInput);
    ImGui::End();
    ImGui::EndFrame();
    ++passes_;
  }
  // The events through the queue, as the window applies them in one slow frame: passes until the
  // queue is empty.
  void burst(const std::vector<KeyEvent>& events) {
    ImGui::SetCurrentContext(context_);
    KeyQueue queue;
    for (const KeyEvent& e : events) queue.push(e);
    ImGuiIO& io = ImGui::GetIO();
    while (!queue.empty()) {
      queue.apply_next(
          io.KeysDown, [](void* u, uint32_t c) { static_cast<ImGuiIO*>(u)->AddInputCharacter(c); }, &io);
      frame(false);
    }
    frame(false);
  }
  // The same events one a frame, each with a frame to itself (a repeat as a release and a press).
  void politely(const std::vector<KeyEvent>& events) {
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    for (const KeyEvent& e : events) {
      if (e.kind == KeyEvent::Character) io.AddInputCharacter(e.character);
      if (e.kind == KeyEvent::Repeat) {
        io.KeysDown[e.key] = false;
        frame(false);
      }
      if (e.kind != KeyEvent::Character) io.KeysDown[e.key] = e.kind != KeyEvent::Release;
      frame(false);
    }
    frame(false);
  }
  const std::string& text() const { return text_; }
  int passes() const { return passes_; }

 private:
  ImGuiContext *context_ = nullptr, *previous_ = nullptr;
  std::string text_;
  int passes_ = 0;
};

// A key as a window system sends it: press, its character (if it has one), release.
void tap(std::vector<KeyEvent>& out, int key, uint32_t character = 0) {
  out.push_back({KeyEvent::Press, key, 0});
  if (character) out.push_back({KeyEvent::Character, 0, character});
  out.push_back({KeyEvent::Release, key, 0});
}
void type(std::vector<KeyEvent>& out, const std::string& text) {
  for (char c : text) {
    if (c == '\n') {
      tap(out, GLFW_KEY_ENTER);
    } else if (c >= 'a' && c <= 'z') {
      tap(out, GLFW_KEY_A + (c - 'a'), static_cast<uint32_t>(c));
    } else {
      tap(out, GLFW_KEY_UNKNOWN, static_cast<uint32_t>(static_cast<unsigned char>(c)));
    }
  }
}
void with_ctrl(std::vector<KeyEvent>& out, int key) {
  out.push_back({KeyEvent::Press, GLFW_KEY_LEFT_CONTROL, 0});
  tap(out, key);
  out.push_back({KeyEvent::Release, GLFW_KEY_LEFT_CONTROL, 0});
}

}  // namespace

TEST(KeyQueue, ReturnInsideABurstIsALineBreak) {
  std::vector<KeyEvent> keys;
  for (int i = 0; i < 8; ++i) type(keys, "\nuniform LtFloat k" + std::to_string(i) + " = 0.1;");
  Editor e("x");
  e.burst(keys);
  std::string expected = "x";
  for (int i = 0; i < 8; ++i) expected += "\nuniform LtFloat k" + std::to_string(i) + " = 0.1;";
  EXPECT_EQ(e.text(), expected);
}

TEST(KeyQueue, EveryBackSpaceDeletesOneCharacter) {
  std::vector<KeyEvent> keys;
  for (int i = 0; i < 3; ++i) tap(keys, GLFW_KEY_BACKSPACE);
  Editor e("abcdef");
  e.burst(keys);
  EXPECT_EQ(e.text(), "abc");
}

TEST(KeyQueue, AHoldDeletesWhatTheWindowSystemRepeats) {
  // Two holds shorter than the repeat delay: a press and a release each, one character each.
  std::vector<KeyEvent> keys;
  tap(keys, GLFW_KEY_BACKSPACE);
  tap(keys, GLFW_KEY_BACKSPACE);
  Editor a("abcdef");
  a.burst(keys);
  EXPECT_EQ(a.text(), "abcd");
  // A long hold: the press and three repeats delete four.
  keys.clear();
  keys.push_back({KeyEvent::Press, GLFW_KEY_BACKSPACE, 0});
  for (int i = 0; i < 3; ++i) keys.push_back({KeyEvent::Repeat, GLFW_KEY_BACKSPACE, 0});
  keys.push_back({KeyEvent::Release, GLFW_KEY_BACKSPACE, 0});
  Editor b("abcdef");
  b.burst(keys);
  EXPECT_EQ(b.text(), "ab");
}

TEST(KeyQueue, ABurstEditsAsKeysOneAFrameDo) {
  // Random edits with every key the editor handles: typing, Return, BackSpace, Delete, the arrows,
  // Home and End, holds, and Ctrl+Z.
  std::mt19937 random(20261225);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<KeyEvent> keys;
    for (int i = 0; i < 30; ++i) {
      switch (random() % 9) {
        case 0:
          type(keys, "ab");
          break;
        case 1:
          type(keys, "\n");
          break;
        case 2:
          tap(keys, GLFW_KEY_BACKSPACE);
          break;
        case 3:
          tap(keys, GLFW_KEY_DELETE);
          break;
        case 4:
          tap(keys, random() % 2 ? GLFW_KEY_LEFT : GLFW_KEY_RIGHT);
          break;
        case 5:
          tap(keys, random() % 2 ? GLFW_KEY_UP : GLFW_KEY_HOME);
          break;
        case 6:
          keys.push_back({KeyEvent::Press, GLFW_KEY_BACKSPACE, 0});
          keys.push_back({KeyEvent::Repeat, GLFW_KEY_BACKSPACE, 0});
          keys.push_back({KeyEvent::Release, GLFW_KEY_BACKSPACE, 0});
          break;
        case 7:
          with_ctrl(keys, GLFW_KEY_Z);
          break;
        default:
          type(keys, "x;");
          break;
      }
    }
    Editor burst("first line\nsecond line\n");
    burst.burst(keys);
    Editor polite("first line\nsecond line\n");
    polite.politely(keys);
    EXPECT_EQ(burst.text(), polite.text()) << "trial " << trial;
    compared += burst.text() != "first line\nsecond line\n";
  }
  EXPECT_GT(compared, 30) << "the edits changed nothing: the widget did not have the keyboard";
}
// Short edits that end in Ctrl+Z, each against the same keys one a frame: the characters typed
// just before Ctrl goes down are typed, not dropped as typed with Ctrl.
TEST(KeyQueue, ModifiersFollowTheCharactersBeforeThem) {
  const char* seqs[] = {"t", "tz", "tbz", "tbbz", "tzz", "trz", "tlz", "tdz", "thz"};
  for (const char* q : seqs) {
    std::vector<KeyEvent> keys;
    for (const char* c = q; *c; ++c) {
      if (*c == 't') type(keys, "ab");
      if (*c == 'z') with_ctrl(keys, GLFW_KEY_Z);
      if (*c == 'b') tap(keys, GLFW_KEY_BACKSPACE);
      if (*c == 'r') type(keys, "\n");
      if (*c == 'l') tap(keys, GLFW_KEY_LEFT);
      if (*c == 'd') tap(keys, GLFW_KEY_DELETE);
      if (*c == 'h') tap(keys, GLFW_KEY_HOME);
    }
    Editor a("xy\n"), b("xy\n");
    a.burst(keys);
    b.politely(keys);
    EXPECT_EQ(a.text(), b.text()) << q;
  }
}
