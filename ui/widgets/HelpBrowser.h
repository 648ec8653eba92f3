// SPDX-License-Identifier: MIT
#pragma once
// HelpBrowser: the in-app manual. Markdown pages compiled into the resources (:/help/<page>.md,
// from resources/help/) shown in a QTextBrowser, with a contents list, back/forward/home and a
// text-size control (a projector wants larger text than a laptop).
// Links between pages are ordinary relative Markdown links ("method.md#…" resolves against the
// current page); http(s) links open in the system browser.
// Equations are images, ![text](equations/NAME.svg), typeset once from LaTeX by
// resources/help/make-equations.sh. QTextBrowser would show an SVG at its natural size whatever
// the text size, so each page's SVGs are re-rendered (through Qt's SVG image plugin) at the
// text's size and the screen's pixel ratio whenever the page, A−/A+ or the application font
// (presentation mode) changes: the equations grow with the words around them and stay sharp.
#include <QString>
#include <QStringList>
#include <QUrl>
#include <QWidget>

class QEvent;
class QListWidget;
class QTextBrowser;
class QToolButton;

namespace hsmc::ui {

class HelpBrowser : public QWidget {
    Q_OBJECT
public:
    explicit HelpBrowser(QWidget* parent = nullptr);

    /// Shows a page by name: "index", "method", "conventions", "parameters", "plants",
    /// "class-demo", "figures", "design".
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

    /// Logical pixels per TeX point at which the page's equations are drawn: they are set in
    /// 12 pt type, shown a little larger than the body text (Computer Modern reads smaller than
    /// the sans-serif body font at the same size).
    [[nodiscard]] double equationScale() const;

signals:
    void pageChanged(const QString& page, const QString& title);

protected:
    void changeEvent(QEvent* event) override;

private:
    void onSourceChanged(const QUrl& url);
    /// The body font: the widget's font (the application's) × 1.1, plus the A−/A+ steps.
    void applyTextSize();
    /// Re-renders every SVG image of the document at equationScale().
    void fitEquations();
    /// The contents list as wide as its longest title.
    void fitContents();

    QTextBrowser* browser_ = nullptr;
    QListWidget* contents_ = nullptr;
    QToolButton* back_ = nullptr;
    QToolButton* forward_ = nullptr;
    QToolButton* home_ = nullptr;
    QString title_;
    int textSteps_ = 0;  ///< A+ clicks minus A− clicks, 1 pt each
};

}  // namespace hsmc::ui
