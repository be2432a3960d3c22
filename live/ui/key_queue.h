#pragma once
// Every key counts: keyboard events queued in the order the window system sent them, and applied
// to Dear ImGui in that order at any frame rate.
//
// Dear ImGui 1.86 reads keys as states once a frame: two BackSpaces pressed and released within
// one slow frame look like none, Return typed between characters is applied after all of them,
// and its own key repeat fires from the frame's length (a 150 ms hold repeats once a frame is
// longer than the repeat delay). So the window's GLFW callbacks append here instead, and each
// window frame runs as many short UI passes as the queue needs (KeyQueue::apply_next), each
// taking at most one key press, the characters typed before it, and the releases; repeats are the
// window system's own (GLFW_REPEAT), each one a press, so a hold deletes what it deletes in any
// other program.
#include <cstddef>
#include <cstdint>
#include <deque>

namespace lightshop::live::ui {

struct KeyEvent {
  enum Kind { Press, Repeat, Release, Character } kind = Press;
  int key = 0;             // GLFW key code (Press, Repeat, Release)
  uint32_t character = 0;  // Unicode code point (Character)
};

class KeyQueue {
 public:
  static constexpr int kKeys = 512;
  void push(KeyEvent e) { events_.push_back(e); }
  bool empty() const { return events_.empty(); }
  size_t size() const { return events_.size(); }

  // Applies the next events that one UI pass can show in order: characters and releases up to
  // and including one press (a press of a key already down is first a release, in a pass of its
  // own). Modifier presses ride along with the press that follows them, never with characters
  // typed before them. `down` is io.KeysDown;
  // `type(user, c)` adds a character (io.AddInputCharacter). Returns the number of events applied,
  // 0 when the queue was empty.
  int apply_next(bool down[kKeys], void (*type)(void*, uint32_t), void* user);

  // Whether `key` is a modifier (Shift, Ctrl, Alt, Super): a state, not a keystroke.
  static bool is_modifier(int key);

 private:
  std::deque<KeyEvent> events_;
};

}  // namespace lightshop::live::ui
