// HelpBrowser: every page loads from the resources with text and a title, the contents list and
// showPage() navigate, back/forward work, and every internal link resolves to a page that exists.
#include "HelpBrowser.h"

#include <QFile>
#include <QListWidget>
#include <QSignalSpy>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextFragment>
#include <QtTest>

using hsmc::ui::HelpBrowser;

namespace {
// Every anchor in the document, by walking its text fragments.
QStringList links(const QTextDocument* doc)
{
    QStringList out;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextCharFormat f = it.fragment().charFormat();
            if (f.isAnchor() && !f.anchorHref().isEmpty() && !out.contains(f.anchorHref())) out << f.anchorHref();
        }
    return out;
}
}  // namespace

class TestHelpBrowser : public QObject {
    Q_OBJECT
private slots:
    void contractPagesExist();
    void everyPageLoads_data();
    void everyPageLoads();
    void internalLinksResolve_data() { everyPageLoads_data(); }
    void internalLinksResolve();
    void contentsListNavigates();
    void backAndForward();
    void unknownPageShowsIndex();
    void iconsExist();
};

void TestHelpBrowser::contractPagesExist()
{
    // The pages named in WidgetsApi.md (the lab window's Help menu uses them).
    for (const char* p : {"index", "method", "parameters", "class-demo", "figures", "plants"}) {
        QVERIFY2(HelpBrowser::pages().contains(QString::fromLatin1(p)), p);
        QVERIFY2(QFile::exists(QStringLiteral(":/help/%1.md").arg(QLatin1String(p))), p);
    }
}

void TestHelpBrowser::everyPageLoads_data()
{
    QTest::addColumn<QString>("page");
    for (const QString& p : HelpBrowser::pages()) QTest::newRow(qPrintable(p)) << p;
}

void TestHelpBrowser::everyPageLoads()
{
    QFETCH(QString, page);
    HelpBrowser h;
    QSignalSpy spy(&h, &HelpBrowser::pageChanged);
    h.showPage(page);
    QCOMPARE(h.currentPage(), page);
    QVERIFY(!h.currentTitle().isEmpty());
    QVERIFY(h.currentTitle() != page);  // a real heading, not the fallback
    const QString text = h.browser()->toPlainText();
    QVERIFY2(text.size() > 400, qPrintable(page));
    QVERIFY(text.contains(h.currentTitle()));
    // Markdown was rendered, not shown raw: no heading hashes or link brackets survive.
    QVERIFY(!text.contains(QStringLiteral("\n# ")));
    QVERIFY(!text.contains(QStringLiteral("](")));
    if (page != QStringLiteral("index")) QCOMPARE(spy.count(), 1);
}

void TestHelpBrowser::internalLinksResolve()
{
    QFETCH(QString, page);
    HelpBrowser h;
    h.showPage(page);
    const QStringList hrefs = links(h.browser()->document());
    if (page == QStringLiteral("index")) QVERIFY(hrefs.size() >= 5);  // the contents
    for (const QString& href : hrefs) {
        const QUrl url = h.browser()->source().resolved(QUrl(href));
        if (url.scheme() == QStringLiteral("http") || url.scheme() == QStringLiteral("https")) continue;
        QCOMPARE(url.scheme(), QStringLiteral("qrc"));
        QVERIFY2(QFile::exists(QLatin1Char(':') + url.path()), qPrintable(page + " -> " + href));
        // Following the link lands on that page with its title.
        HelpBrowser follow;
        follow.showPage(page);
        follow.browser()->setSource(QUrl(href));
        QCOMPARE(follow.currentPage(), url.fileName().chopped(3));
        QVERIFY(!follow.currentTitle().isEmpty());
        QVERIFY(follow.browser()->toPlainText().size() > 400);
    }
}

void TestHelpBrowser::contentsListNavigates()
{
    HelpBrowser h;
    auto* list = h.findChild<QListWidget*>(QStringLiteral("helpContents"));
    QVERIFY(list);
    QCOMPARE(list->count(), HelpBrowser::pages().size());
    h.resize(800, 600);
    h.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h));
    for (int i = 0; i < list->count(); ++i) {
        const QRect r = list->visualItemRect(list->item(i));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, r.center());
        QCOMPARE(h.currentPage(), HelpBrowser::pages().at(i));
        QCOMPARE(list->currentRow(), i);
    }
}

void TestHelpBrowser::backAndForward()
{
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    h.showPage(QStringLiteral("figures"));
    QVERIFY(h.browser()->isBackwardAvailable());
    h.browser()->backward();
    QCOMPARE(h.currentPage(), QStringLiteral("method"));
    h.browser()->forward();
    QCOMPARE(h.currentPage(), QStringLiteral("figures"));
}

void TestHelpBrowser::unknownPageShowsIndex()
{
    HelpBrowser h;
    h.showPage(QStringLiteral("method"));
    h.showPage(QStringLiteral("no-such-page"));
    QCOMPARE(h.currentPage(), QStringLiteral("index"));
}

void TestHelpBrowser::iconsExist()
{
    for (const char* n : {"hsmc-lab", "run", "pause", "step", "reset"})
        QVERIFY2(QFile::exists(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(n))), n);
}

QTEST_MAIN(TestHelpBrowser)
#include "tst_helpbrowser.moc"
