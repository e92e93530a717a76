// Pop-up menus (GLUT 3 specification §6). A headless GLUT has no pointer to
// pop them up, so menus are built, changed, attached and queried exactly as
// GLUT keeps them, and their callbacks are never called by the loop.
#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

Menu& current_menu(const char* function) {
  require_initialized(function);
  auto it = state().menus.find(state().current_menu);
  if (it == state().menus.end())
    fatal("ERROR:  Function <%s> called with no current menu defined.", function);
  return *it->second;
}

// GLUT numbers items from 1.
MenuItem* item_at(Menu& menu, int item, const char* function) {
  if (item < 1 || item > static_cast<int>(menu.items.size())) {
    warning("%s: menu item %d out of range", function, item);
    return nullptr;
  }
  return &menu.items[static_cast<size_t>(item - 1)];
}

}  // namespace
}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

int glutCreateMenu(void (*callback)(int)) {
  require_initialized("glutCreateMenu");
  GlutState& s = state();
  auto menu = std::make_unique<Menu>();
  menu->id = s.next_menu_id++;
  menu->callback = callback;
  const int id = menu->id;
  s.menus[id] = std::move(menu);
  s.current_menu = id;
  return id;
}

void glutDestroyMenu(int menu) {
  require_initialized("glutDestroyMenu");
  GlutState& s = state();
  s.menus.erase(menu);
  if (s.current_menu == menu) s.current_menu = 0;
  for (auto& [id, window] : s.windows)
    for (int& attached : window->attached_menu)
      if (attached == menu) attached = 0;
}

int glutGetMenu(void) {
  require_initialized("glutGetMenu");
  return state().menus.count(state().current_menu) ? state().current_menu : 0;
}

void glutSetMenu(int menu) {
  require_initialized("glutSetMenu");
  if (!state().menus.count(menu)) return warning("glutSetMenu(): menu %d not found", menu);
  state().current_menu = menu;
}

void glutAddMenuEntry(const char* label, int value) {
  current_menu("glutAddMenuEntry").items.push_back({label ? label : "", value, false});
}

void glutAddSubMenu(const char* label, int submenu) {
  Menu& menu = current_menu("glutAddSubMenu");
  if (!state().menus.count(submenu)) return warning("glutAddSubMenu(): menu %d not found", submenu);
  menu.items.push_back({label ? label : "", submenu, true});
}

void glutChangeToMenuEntry(int item, const char* label, int value) {
  if (MenuItem* entry =
          item_at(current_menu("glutChangeToMenuEntry"), item, "glutChangeToMenuEntry"))
    *entry = {label ? label : "", value, false};
}

void glutChangeToSubMenu(int item, const char* label, int submenu) {
  if (MenuItem* entry = item_at(current_menu("glutChangeToSubMenu"), item, "glutChangeToSubMenu"))
    *entry = {label ? label : "", submenu, true};
}

void glutRemoveMenuItem(int item) {
  Menu& menu = current_menu("glutRemoveMenuItem");
  if (item_at(menu, item, "glutRemoveMenuItem")) menu.items.erase(menu.items.begin() + (item - 1));
}

void glutAttachMenu(int button) {
  Window& window = current_window("glutAttachMenu");
  const int menu = current_menu("glutAttachMenu").id;
  if (button >= 0 && button < 3) window.attached_menu[button] = menu;
}

void glutDetachMenu(int button) {
  Window& window = current_window("glutDetachMenu");
  if (button >= 0 && button < 3) window.attached_menu[button] = 0;
}

void glutSetMenuFont(int, void*) {}
void* glutGetMenuData(void) {
  return current_menu("glutGetMenuData").user_data;
}
void glutSetMenuData(void* data) {
  current_menu("glutSetMenuData").user_data = data;
}

}  // extern "C"
