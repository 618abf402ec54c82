#pragma once

/// CodeEditor: a QPlainTextEdit with a line-number gutter, for the Programming window's TP
/// program. The gutter paints the 1-based file line numbers (what problems and run-time errors
/// name, docs/design.md §7) and marks the line the program is running.
///
/// Threading: GUI thread only.

#include <QPlainTextEdit>

namespace deltalab::app {

class CodeEditor : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit CodeEditor(QWidget* parent = nullptr);

    /// The gutter's width for the current line count [px].
    int lineNumberAreaWidth() const;
    /// Marks `line` (1-based) in the gutter with an arrow; 0 = none.
    void setMarkedLine(int line);
    int markedLine() const { return m_markedLine; }
    /// Moves the cursor to `line`:`column` (1-based) and shows it.
    void goTo(int line, int column);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    friend class LineNumberArea;
    void paintLineNumbers(QPaintEvent* event);
    void updateMargins();
    void onUpdateRequest(const QRect& rect, int dy);

    QWidget* m_lineNumberArea = nullptr;
    int m_markedLine = 0;
};

} // namespace deltalab::app
