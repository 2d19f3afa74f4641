// What the GUI's panel files share: the message colours. Private to the gui module.
#pragma once

#include <imgui.h>

namespace telenano::gui {

inline const ImVec4 kRed{1.0f, 0.42f, 0.38f, 1.0f};    // errors, faults, recording
inline const ImVec4 kGreen{0.45f, 0.9f, 0.45f, 1.0f};  // engaged, done

}  // namespace telenano::gui
