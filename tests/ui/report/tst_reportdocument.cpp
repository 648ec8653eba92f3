// SPDX-License-Identifier: MIT
// ReportDocument: the Markdown and the HTML say the same thing, checked by reading both back
// with Qt's own parsers (md4c for Markdown, Qt's HTML reader) — text that looks like markup
// (|, *, _, <b>, &amp;, backticks, a leading "1." or "-") stays text in both.
#include "ReportDocument.h"

#include <QTextBlock>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextTable>
#include <QtTest>

using namespace hsmc::report;

namespace {

// The first table of a document, or nullptr.
QTextTable* firstTable(QTextDocument& doc)
{
    for (auto it = doc.rootFrame()->begin(); !it.atEnd(); ++it)
        if (auto* t = qobject_cast<QTextTable*>(it.currentFrame())) return t;
    return nullptr;
}

QString cellText(QTextTable* t, int row, int column)
{
    const QTextTableCell c = t->cellAt(row, column);
    QTextCursor cur = c.firstCursorPosition();
    cur.setPosition(c.lastCursorPosition().position(), QTextCursor::KeepAnchor);
    return cur.selectedText();
}

QString normalised(QString s)
{
    s.replace(QChar::ParagraphSeparator, QLatin1Char('\n'));
    s.replace(QChar::LineSeparator, QLatin1Char('\n'));
    s.replace(QChar(QChar::Nbsp), QLatin1Char(' '));
    QStringList lines;
    for (const QString& l : s.split(QLatin1Char('\n')))
        if (!l.trimmed().isEmpty()) lines << l.simplified();
    return lines.join(QLatin1Char('\n'));
}

const QStringList kTricky{"peak |u| [N·m]", "a*b*c",         "S_scale and _x_", "<b>not bold</b>", "&amp; stays",
                          "`q` ticks",      "~~no strike~~", "[not](a link)",   "back\\slash"};

ReportDocument sample()
{
    ReportDocument d("Report — title with |bars| and *stars*");
    d.heading(2, "Verdicts");
    d.paragraph({plain("C1 is "), strong("REPRODUCED"), plain(" with "), code("mismatch = none"), plain(".")});
    d.paragraph("1. not a list item");
    d.paragraph("- not a bullet either");
    d.paragraph("# not a heading");
    d.heading(3, "Metrics");
    std::vector<QStringList> rows;
    for (const QString& t : kTricky) rows.push_back({t, "1.5"});
    d.table({"Metric | name", "HRSMC"}, rows);
    d.bulletList({{plain("first "), strong("bold")}, {code("a|b"), plain(" in code")}});
    d.codeBlock("hsmc-cli reproduce --out \"a b\"\nline two with ``` fence");
    return d;
}

}  // namespace

class TestReportDocument : public QObject {
    Q_OBJECT

private slots:
    void markdownAndHtmlReadBackAlike()
    {
        const ReportDocument d = sample();
        QTextDocument md, html;
        md.setMarkdown(d.toMarkdown());
        html.setHtml(d.toHtml());
        QCOMPARE(normalised(md.toPlainText()), normalised(html.toPlainText()));
        QVERIFY(normalised(md.toPlainText()).contains("C1 is REPRODUCED with mismatch = none."));
    }

    void trickyTextStaysText()
    {
        const ReportDocument d = sample();
        for (const bool fromMarkdown : {true, false}) {
            QTextDocument doc;
            if (fromMarkdown)
                doc.setMarkdown(d.toMarkdown());
            else
                doc.setHtml(d.toHtml());
            QTextTable* t = firstTable(doc);
            QVERIFY2(t, fromMarkdown ? "markdown" : "html");
            QCOMPARE(t->columns(), 2);
            QCOMPARE(t->rows(), 1 + int(kTricky.size()));
            QCOMPARE(cellText(t, 0, 0), QString("Metric | name"));
            for (int i = 0; i < kTricky.size(); ++i) {
                QCOMPARE(cellText(t, i + 1, 0), kTricky[i]);
                QCOMPARE(cellText(t, i + 1, 1), QString("1.5"));
            }
            const QString text = normalised(doc.toPlainText());
            QVERIFY2(text.contains("1. not a list item"), qPrintable(text));
            QVERIFY(text.contains("- not a bullet either"));
            QVERIFY(text.contains("# not a heading"));
            QVERIFY(text.contains("Report — title with |bars| and *stars*"));
            QVERIFY(text.contains("a|b in code"));
            QVERIFY(text.contains("line two with ``` fence"));
        }
    }

    void structureSurvives()
    {
        const ReportDocument d = sample();
        for (const bool fromMarkdown : {true, false}) {
            QTextDocument doc;
            if (fromMarkdown)
                doc.setMarkdown(d.toMarkdown());
            else
                doc.setHtml(d.toHtml());
            QStringList headings, listItems;
            bool boldSeen = false;
            for (QTextBlock b = doc.begin(); b.isValid(); b = b.next()) {
                if (b.blockFormat().headingLevel() > 0)
                    headings << QString("%1 %2").arg(b.blockFormat().headingLevel()).arg(b.text());
                if (b.textList()) listItems << b.text();
                for (auto it = b.begin(); !it.atEnd(); ++it)
                    if (it.fragment().text() == "REPRODUCED")
                        boldSeen = it.fragment().charFormat().fontWeight() >= QFont::Bold;
            }
            const QStringList wantHeadings{"1 Report — title with |bars| and *stars*", "2 Verdicts", "3 Metrics"};
            QCOMPARE(headings, wantHeadings);
            QCOMPARE(listItems, (QStringList{"first bold", "a|b in code"}));
            QVERIFY(boldSeen);
        }
    }

    void figuresPointAtTheirFile()
    {
        ReportDocument d("Figures");
        d.figure("default/fig07_pendubot_link1_k1-0.01.png", "Fig. 7 — link 1 (default)");
        const QString md = d.toMarkdown();
        QVERIFY2(md.contains("![Fig. 7 — link 1 (default)](default/fig07_pendubot_link1_k1-0.01.png)"), qPrintable(md));
        const QString html = d.toHtml();
        QVERIFY(
            html.contains("<img src=\"default/fig07_pendubot_link1_k1-0.01.png\" alt=\"Fig. 7 — link 1 (default)\">"));
        QVERIFY(html.contains("<figcaption>Fig. 7 — link 1 (default)</figcaption>"));
        // Both parsers see an image of that file.
        for (const bool fromMarkdown : {true, false}) {
            QTextDocument doc;
            if (fromMarkdown)
                doc.setMarkdown(md);
            else
                doc.setHtml(html);
            QString image;
            for (QTextBlock b = doc.begin(); b.isValid(); b = b.next())
                for (auto it = b.begin(); !it.atEnd(); ++it)
                    if (it.fragment().charFormat().isImageFormat())
                        image = it.fragment().charFormat().toImageFormat().name();
            QCOMPARE(image, QString("default/fig07_pendubot_link1_k1-0.01.png"));
        }
    }

    void htmlIsAStandalonePage()
    {
        const QString html = sample().toHtml();
        QVERIFY(html.startsWith("<!DOCTYPE html>"));
        QVERIFY(html.contains("<meta charset=\"utf-8\">"));
        QVERIFY(html.contains("<title>Report — title with |bars| and *stars*</title>"));
        QVERIFY(html.contains("&lt;b&gt;not bold&lt;/b&gt;"));
        QVERIFY(html.trimmed().endsWith("</html>"));
    }
};

QTEST_MAIN(TestReportDocument)
#include "tst_reportdocument.moc"
