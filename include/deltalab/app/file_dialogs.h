#pragma once

/// The modal questions windows ask (which file, save the changes?), as injectable functions:
/// a modal dialog would block a GUI test (docs/design.md §9), so each window holds one of these and
/// tests replace it. The defaults below are the real Qt dialogs.

#include <functional>

#include <QFileDialog>
#include <QMessageBox>
#include <QString>

namespace deltalab::app {

/// Returns the chosen path, or an empty string when the user cancelled.
using FileChooser = std::function<QString(QWidget* parent, const QString& caption,
                                          const QString& directory, const QString& filter)>;
/// A save chooser that also offers file types: `filter` lists them (";;"-separated);
/// `selectedFilter` comes in as the one to preselect and goes out as the one the user chose.
/// Returns the chosen path, or an empty string when the user cancelled.
using FileTypeChooser =
    std::function<QString(QWidget* parent, const QString& caption, const QString& directory,
                          const QString& filter, QString* selectedFilter)>;
/// Save, Discard or Cancel for unsaved changes.
using UnsavedChangesQuestion = std::function<QMessageBox::StandardButton(QWidget* parent)>;

inline FileChooser openFileDialog() {
    return [](QWidget* p, const QString& caption, const QString& dir, const QString& filter) {
        return QFileDialog::getOpenFileName(p, caption, dir, filter);
    };
}

inline FileChooser saveFileDialog() {
    return [](QWidget* p, const QString& caption, const QString& dir, const QString& filter) {
        return QFileDialog::getSaveFileName(p, caption, dir, filter);
    };
}

inline FileTypeChooser saveFileTypeDialog() {
    return [](QWidget* p, const QString& caption, const QString& dir, const QString& filter,
              QString* selectedFilter) {
        return QFileDialog::getSaveFileName(p, caption, dir, filter, selectedFilter);
    };
}

/// Save / Discard / Cancel, defaulting to Save.
inline UnsavedChangesQuestion unsavedChangesDialog(const QString& title, const QString& text) {
    return [title, text](QWidget* p) {
        return QMessageBox::question(p, title, text,
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                     QMessageBox::Save);
    };
}

/// What a window does with unsaved changes before they would be lost: true when it is fine to
/// go on (saved, discarded, or nothing to save).
inline bool resolveUnsavedChanges(bool modified, const UnsavedChangesQuestion& ask, QWidget* parent,
                                  const std::function<bool()>& save) {
    if (!modified) {
        return true;
    }
    switch (ask(parent)) {
    case QMessageBox::Save: return save();
    case QMessageBox::Discard: return true;
    default: return false;
    }
}

/// Open…: once the unsaved changes are resolved (`maybeSave` false: the user cancelled), loads
/// the file the user picks with `chooser`, if any.
inline void openFile(QWidget* parent, const std::function<bool()>& maybeSave,
                     const FileChooser& chooser, const QString& caption, const QString& directory,
                     const QString& filter, const std::function<void(const QString&)>& load) {
    if (!maybeSave()) {
        return;
    }
    const QString path = chooser(parent, caption, directory, filter);
    if (!path.isEmpty()) {
        load(path);
    }
}

} // namespace deltalab::app
