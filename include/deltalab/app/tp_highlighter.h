#pragma once

/// TpHighlighter: colours a TP program (docs/design.md §7) in the Programming window's editor —
/// keywords, registers and I/O, labels, comments and `(notes)`, numbers, LS section headers.
/// Only colour: the program's meaning comes from core's parser, never from these patterns.
///
/// Threading: GUI thread only (it belongs to the editor's document).

#include <vector>

#include <QRegularExpression>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace deltalab::app {

class TpHighlighter : public QSyntaxHighlighter {
    Q_OBJECT
public:
    explicit TpHighlighter(QTextDocument* document);

protected:
    void highlightBlock(const QString& text) override;

private:
    struct Rule {
        QRegularExpression pattern;
        QTextCharFormat format;
    };
    std::vector<Rule> m_rules;
    QTextCharFormat m_comment;
    QTextCharFormat m_note;
};

} // namespace deltalab::app
