#pragma once

/// Names of enum values kept as data: one table per enum instead of a switch per enum.

#include <cstddef>

namespace deltalab::core {

template <typename E>
struct EnumName {
    E value;
    const char* name;
};

/// The name `names` gives `value`; `unknown` when the table has no row for it.
template <typename E, std::size_t N>
constexpr const char* nameOf(E value, const EnumName<E> (&names)[N], const char* unknown = "?") {
    for (const EnumName<E>& n : names) {
        if (n.value == value) {
            return n.name;
        }
    }
    return unknown;
}

} // namespace deltalab::core
