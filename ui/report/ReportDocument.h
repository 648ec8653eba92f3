// SPDX-License-Identifier: MIT
#pragma once
// A small typed document — headings, paragraphs, lists, tables, code and figures — written out as
// Markdown and as a standalone HTML page that say the same thing.
//
// Why not QTextDocument: its Markdown writer (Qt 6.4) escapes nothing, so a table cell such as
// "peak |u|" ends the cell early and "S_scale" or "a*b" can turn into emphasis, and its HTML is
// Qt's rich-text dialect (inline styles, 9 pt type). The model here is only what a report needs;
// each writer escapes for its own format.
#include <QString>
#include <QStringList>

#include <vector>

namespace hsmc::report {

/// A run of inline text in one style.
struct ReportSpan {
    enum class Style { Plain, Strong, Code };
    Style style = Style::Plain;
    QString text;  ///< as people read it; the writers escape it (line breaks become spaces)
};
/// A line of inline text: spans one after another.
using ReportText = std::vector<ReportSpan>;

[[nodiscard]] inline ReportSpan plain(const QString& t)
{
    return {ReportSpan::Style::Plain, t};
}
[[nodiscard]] inline ReportSpan strong(const QString& t)
{
    return {ReportSpan::Style::Strong, t};
}
[[nodiscard]] inline ReportSpan code(const QString& t)
{
    return {ReportSpan::Style::Code, t};
}

class ReportDocument {
public:
    /// title: the top heading and the HTML page's title.
    explicit ReportDocument(const QString& title);

    /// A section heading; level 2 (a section) to 4.
    void heading(int level, const QString& text);
    void paragraph(const ReportText& text);
    void paragraph(const QString& text) { paragraph(ReportText{plain(text)}); }
    /// Preformatted lines (a command to rerun), shown as they are.
    void codeBlock(const QString& text);
    void bulletList(const std::vector<ReportText>& items);
    /// A table with a header row; every row has header.size() cells (missing cells are empty).
    void table(const QStringList& header, const std::vector<std::vector<ReportText>>& rows);
    void table(const QStringList& header, const std::vector<QStringList>& rows);
    /// An image file (a path relative to the document) with its caption.
    void figure(const QString& path, const QString& caption);

    [[nodiscard]] const QString& title() const { return title_; }
    [[nodiscard]] QString toMarkdown() const;
    [[nodiscard]] QString toHtml() const;

private:
    struct Block {
        enum class Kind { Heading, Paragraph, Code, List, Table, Figure };
        Kind kind = Kind::Paragraph;
        int level = 0;
        QString text;  // code text, figure path
        QString caption;
        std::vector<ReportText> items;  // paragraph (one), list items
        QStringList header;
        std::vector<std::vector<ReportText>> rows;
    };
    QString title_;
    std::vector<Block> blocks_;
};

}  // namespace hsmc::report
