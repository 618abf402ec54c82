#pragma once

/// The setter's first step: store the new value and say whether it differs from the old one.

namespace deltalab::app {

/// Sets `field` to `value`; true when that changed it (the caller then repaints or refilters).
template <typename T>
bool changeTo(T& field, const T& value) {
    if (field == value) {
        return false;
    }
    field = value;
    return true;
}

} // namespace deltalab::app
