#include "key_queue.h"

#include <algorithm>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace lightshop::live::ui {

bool KeyQueue::is_modifier(int key) {
  return key == GLFW_KEY_LEFT_SHIFT || key == GLFW_KEY_RIGHT_SHIFT || key == GLFW_KEY_LEFT_CONTROL ||
         key == GLFW_KEY_RIGHT_CONTROL || key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT ||
         key == GLFW_KEY_LEFT_SUPER || key == GLFW_KEY_RIGHT_SUPER;
}

int KeyQueue::apply_next(bool down[kKeys], void (*type)(void*, uint32_t), void* user) {
  int applied = 0;
  // Keys released in this pass: pressed again, they must wait for the next one (a release and a
  // press in one pass would look like a key held).
  std::vector<int> released;
  bool typed = false;
  while (!events_.empty()) {
    const KeyEvent e = events_.front();
    const bool valid = e.key >= 0 && e.key < kKeys;
    if (e.kind == KeyEvent::Character) {
      type(user, e.character);
      typed = true;
    } else if (!valid) {
      // Keys GLFW does not know (GLFW_KEY_UNKNOWN): nothing to show.
    } else if (typed && is_modifier(e.key)) {
      // A pass's characters are read with the modifiers the pass has (Dear ImGui drops
      // characters typed with Ctrl): a modifier changed after them waits for the next pass.
      return applied;
    } else if (e.kind == KeyEvent::Release) {
      down[e.key] = false;
      released.push_back(e.key);
    } else if (std::find(released.begin(), released.end(), e.key) != released.end()) {
      return applied;
    } else if (down[e.key]) {
      // Pressed again (a repeat, or a press whose release was lost): up for this pass, down in the
      // next one, so that the pass sees it go down.
      if (applied > 0) return applied;
      down[e.key] = false;
      return 1;
    } else {
      down[e.key] = true;
      events_.pop_front();
      ++applied;
      if (!is_modifier(e.key)) return applied;  // one keystroke a pass, after what came before it
      continue;
    }
    events_.pop_front();
    ++applied;
  }
  return applied;
}

}  // namespace lightshop::live::ui
