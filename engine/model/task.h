// The task a motion is judged by (MODEL.md §6-§7).
#pragma once

namespace jumpsweep {

// vertical: J_perf = z_com(t_f) - z_stand; broad: J_perf = x_com(t_f) - x_com(0).
enum class Task { kVertical, kBroad };

inline const char* TaskName(Task t) { return t == Task::kVertical ? "vertical" : "broad"; }

}  // namespace jumpsweep
