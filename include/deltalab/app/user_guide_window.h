#pragma once

/// UserGuideWindow: Help → User guide. Shows the installed user guide (Markdown, with its
/// screenshots) in a window of its own beside the pendant, with Back, Forward and Home; links to
/// the other pages (program language, register map) open in it too, web links in the browser.
/// Screenshots wider than the page are shown at the page's width. GUI thread only.

#include <QUrl>
#include <QWidget>

class QTextBrowser;

namespace deltalab::app {

class UserGuideWindow : public QWidget {
    Q_OBJECT
public:
    /// Opens `guide` (a user-guide.md).
    explicit UserGuideWindow(const QString& guide, QWidget* parent = nullptr);

    QTextBrowser* browser() const { return m_browser; }

private:
    void onSourceChanged(const QUrl& source);

    QTextBrowser* m_browser = nullptr;
};

} // namespace deltalab::app
