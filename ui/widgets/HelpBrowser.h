#pragma once
// HelpBrowser: the in-app manual. Markdown pages compiled into the resources (:/help/<page>.md,
// from resources/help/) shown in a QTextBrowser, with a contents list, back/forward/home and a
// text-size control (a projector wants larger text than a laptop).
// Links between pages are ordinary relative Markdown links ("method.md#…" resolves against the
// current page); http(s) links open in the system browser.
#include <QString>
#include <QStringList>
#include <QUrl>
#include <QWidget>

class QListWidget;
class QTextBrowser;
class QToolButton;

namespace hsmc::ui {

class HelpBrowser : public QWidget {
    Q_OBJECT
public:
    explicit HelpBrowser(QWidget* parent = nullptr);

    /// Shows a page by name: "index", "method", "parameters", "plants", "class-demo", "figures".
    /// An unknown name shows the index.
    void showPage(const QString& page);

    /// Every page, in contents order.
    [[nodiscard]] static QStringList pages();
    /// The resource URL of a page, e.g. qrc:/help/method.md.
    [[nodiscard]] static QUrl pageUrl(const QString& page);

    /// The page on show (its name) and its title (its first heading).
    [[nodiscard]] QString currentPage() const;
    [[nodiscard]] QString currentTitle() const;
    [[nodiscard]] QTextBrowser* browser() const { return browser_; }

signals:
    void pageChanged(const QString& page, const QString& title);

private:
    void onSourceChanged(const QUrl& url);

    QTextBrowser* browser_ = nullptr;
    QListWidget* contents_ = nullptr;
    QToolButton* back_ = nullptr;
    QToolButton* forward_ = nullptr;
    QToolButton* home_ = nullptr;
    QString title_;
};

}  // namespace hsmc::ui
