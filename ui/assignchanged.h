#pragma once
// The first half of a painted widget's or item's setter: take the value, say whether it changed.

namespace musb::ui {

/// Gives state the value; true if that changed it (the caller then repaints), false if state
/// already held it.
template <class T>
bool assignChanged(T &state, const T &value)
{
    if (state == value)
        return false;
    state = value;
    return true;
}

} // namespace musb::ui
