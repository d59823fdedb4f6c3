// The V menu on the canvas: sets the selected point's handle type (free, aligned, mirrored, auto,
// vector; core/handle_type.hpp) as one undo step through CanvasTools::set_selected_handle_type.
// V opens it at the pointer; a click on an entry or its number key (1-5) chooses; Escape or a
// click elsewhere closes it. While it is open the editor's own single-key shortcuts are off, so
// 1-4 choose a type here rather than a curve kind.
#pragma once

#include "canvas_tools.hpp"
#include "document.hpp"
#include "status_bar.hpp"

#include <optional>

namespace mp {

// What one frame of the menu did.
struct HandleTypeMenuFrame {
    std::optional<StatusMessage> message; // a choice, or why V did not open the menu
    bool edited = false;                  // the scene changed (one undo step)
    bool open = false;                    // the menu is open after this frame
};

// Opens the menu when V was pressed (`keys_free`: no text field or modal has the keyboard) and
// draws it while open. Call inside the canvas window.
HandleTypeMenuFrame draw_handle_type_menu(Document& doc, CanvasTools& tools, bool keys_free);

} // namespace mp
