#pragma once

/// A window's Qt Designer form (ui/*.ui), made and set up in one step.

#include <memory>

class QWidget;

namespace deltalab::app {

/// `Form` built into `window`: its widgets become the window's children and its on_…_…()
/// slots are connected by name.
template <typename Form, typename Window>
std::unique_ptr<Form> setUpForm(Window* window) {
    auto form = std::make_unique<Form>();
    form->setupUi(window);
    return form;
}

} // namespace deltalab::app
