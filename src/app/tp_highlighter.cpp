#include <algorithm>

#include <deltalab/app/tp_highlighter.h>
#include <deltalab/core/tp_language.h>

namespace deltalab::app {

namespace {

QTextCharFormat makeFormat(const QColor& color, bool bold = false, bool italic = false) {
    QTextCharFormat f;
    f.setForeground(color);
    if (bold) {
        f.setFontWeight(QFont::Bold);
    }
    f.setFontItalic(italic);
    return f;
}

QRegularExpression pattern(const QString& re) {
    return QRegularExpression(re, QRegularExpression::CaseInsensitiveOption);
}

/// `A|B|…` of the language's words with one of `roles` (core/tp_language.h), with the digits
/// of those written with their number (CNT100).
QString words(std::initializer_list<core::tp::WordRole> roles) {
    QStringList alternatives;
    for (const core::tp::WordInfo& w : core::tp::kWords) {
        if (std::find(roles.begin(), roles.end(), w.role) == roles.end()) {
            continue;
        }
        QString text = QString::fromLatin1(w.text.data(), static_cast<qsizetype>(w.text.size()));
        if (w.takesDigits) {
            text += QStringLiteral(R"(\d*)");
        }
        alternatives << text;
    }
    return alternatives.join(QLatin1Char('|'));
}

} // namespace

TpHighlighter::TpHighlighter(QTextDocument* document)
    : QSyntaxHighlighter(document)
    , m_comment(makeFormat(QColor(0x6a, 0x73, 0x7d), false, true))
    , m_note(makeFormat(QColor(0x8a, 0x8f, 0x98), false, true)) {
    // Later rules win where they overlap.
    m_rules.push_back(
        {pattern(QStringLiteral(R"(\b\d+(\.\d+)?\b)")), makeFormat(QColor(0x09, 0x86, 0x58))});
    using core::tp::WordRole;
    m_rules.push_back({pattern(QStringLiteral(R"(\b(%1)\b)")
                                   .arg(words({WordRole::Command, WordRole::Clause, WordRole::Value,
                                               WordRole::Operator}))),
                       makeFormat(QColor(0x00, 0x4f, 0xb5), true)});
    m_rules.push_back({pattern(QStringLiteral(R"(\b(mm/sec|cm/min|sec)\b|%)")),
                       makeFormat(QColor(0x09, 0x86, 0x58))});
    m_rules.push_back(
        {pattern(QStringLiteral(R"(\b(%1)\[[^\]]*\])").arg(words({WordRole::Register}))),
         makeFormat(QColor(0x8b, 0x3d, 0xb5))});
    m_rules.push_back({pattern(QStringLiteral(R"(\b(%1)\[[^\]]*\])").arg(words({WordRole::Io}))),
                       makeFormat(QColor(0xc2, 0x5e, 0x00))});
    m_rules.push_back({pattern(QStringLiteral(R"(\bLBL\[[^\]]*\])")),
                       makeFormat(QColor(0xb3, 0x12, 0x4e), true)});
    m_rules.push_back(
        {pattern(QStringLiteral(R"(^\s*\d+:)")), makeFormat(QColor(0x8a, 0x8f, 0x98))});
    m_rules.push_back({pattern(QStringLiteral(R"(^/(PROG|ATTR|MN|POS|END)\b.*$)")),
                       makeFormat(QColor(0x5b, 0x2c, 0x91), true)});
}

void TpHighlighter::highlightBlock(const QString& text) {
    // The block state is the LS section the line is in: header lines (/ATTR) and /POS data are
    // not statements, so only their section line and numbers are coloured.
    enum Section { Body = 0, Header = 1, Positions = 2 };
    int section = std::max(0, previousBlockState());
    if (text.startsWith(QLatin1String("/PROG")) || text.startsWith(QLatin1String("/ATTR"))) {
        section = Header;
    } else if (text.startsWith(QLatin1String("/MN"))) {
        section = Body;
    } else if (text.startsWith(QLatin1String("/POS"))) {
        section = Positions;
    }
    setCurrentBlockState(section);
    if (section != Body || text.startsWith(QLatin1Char('/'))) {
        if (section == Positions) {
            const Rule& numbers = m_rules.front();
            for (auto it = numbers.pattern.globalMatch(text); it.hasNext();) {
                const auto m = it.next();
                setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()),
                          numbers.format);
            }
        } else if (!text.startsWith(QLatin1Char('/'))) {
            setFormat(0, static_cast<int>(text.size()), m_note);
        }
        if (text.startsWith(QLatin1Char('/'))) {
            setFormat(0, static_cast<int>(text.size()), m_rules.back().format);
        }
        return;
    }
    for (const Rule& rule : m_rules) {
        auto it = rule.pattern.globalMatch(text);
        while (it.hasNext()) {
            const auto m = it.next();
            setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()),
                      rule.format);
        }
    }
    // A `!` comment or a `//` disabled line after the optional line number.
    static const QRegularExpression comment(QStringLiteral(R"(^(\s*\d+:)?\s*(!|//))"));
    if (const auto m = comment.match(text); m.hasMatch()) {
        const auto start = static_cast<int>(m.capturedStart(2));
        setFormat(start, static_cast<int>(text.size()) - start, m_comment);
        return;
    }
    // Notes: text after the statement's `;` (the thesis' "(…)" comments).
    const auto semicolon = text.indexOf(QLatin1Char(';'));
    if (semicolon >= 0 && semicolon + 1 < text.size()) {
        setFormat(static_cast<int>(semicolon + 1), static_cast<int>(text.size() - semicolon - 1),
                  m_note);
    }
}

} // namespace deltalab::app
