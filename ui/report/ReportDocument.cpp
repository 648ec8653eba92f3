// SPDX-License-Identifier: MIT
#include "ReportDocument.h"

#include <QRegularExpression>
#include <QUrl>

#include <algorithm>

namespace hsmc::report {

namespace {

QString oneLine(QString s)
{
    s.replace(QLatin1String("\r\n"), QLatin1String(" "));
    s.replace(QLatin1Char('\n'), QLatin1Char(' '));
    s.replace(QLatin1Char('\r'), QLatin1Char(' '));
    return s;
}

// CommonMark lets a backslash escape any ASCII punctuation. Only what could start markup here
// is escaped, so the Markdown stays readable as text: backslashes, code spans, `*` and `~`
// (emphasis, strikethrough), `_` outside a word (inside one, as in S_scale, it is literal),
// `<` before a tag-like character, `&` before an entity-like one, brackets in text that could
// read as a link, and `|` in table cells.
QString markdownEscape(const QString& text, bool tableCell = false)
{
    const QString t = oneLine(text);
    const bool linkLike = t.contains(QLatin1String("](")) || t.contains(QLatin1String("]["));
    auto alnum = [&](qsizetype i) { return i >= 0 && i < t.size() && t[i].isLetterOrNumber(); };
    QString out;
    out.reserve(t.size() + 8);
    for (qsizetype i = 0; i < t.size(); ++i) {
        const QChar c = t[i];
        const QChar next = i + 1 < t.size() ? t[i + 1] : QChar();
        bool escape = false;
        switch (c.unicode()) {
            case '\\':
            case '`':
            case '*':
            case '~':
                escape = true;
                break;
            case '_':
                escape = !(alnum(i - 1) && alnum(i + 1));
                break;
            case '<':
                escape =
                    next.isLetter() || next == QLatin1Char('/') || next == QLatin1Char('!') || next == QLatin1Char('?');
                break;
            case '&':
                escape = next.isLetterOrNumber() || next == QLatin1Char('#');
                break;
            case '[':
            case ']':
                escape = linkLike;
                break;
            case '|':
                escape = tableCell;
                break;
            default:
                break;
        }
        if (escape) out += QLatin1Char('\\');
        out += c;
    }
    return out;
}

// What would make a paragraph's first characters a heading, a list item or a quote.
QString markdownEscapeLineStart(QString line)
{
    static const QRegularExpression ordered(QStringLiteral(R"(^(\d+)([.)]))"));
    if (line.startsWith(QLatin1Char('#')) || line.startsWith(QLatin1Char('-')) || line.startsWith(QLatin1Char('+')) ||
        line.startsWith(QLatin1Char('=')))
        return QLatin1Char('\\') + line;
    const auto m = ordered.match(line);
    if (m.hasMatch()) line.insert(m.capturedEnd(1), QLatin1Char('\\'));
    return line;
}

// A code span whose fence is longer than any backtick run inside it.
QString markdownCode(const QString& text)
{
    const QString t = oneLine(text);
    int longest = 0, run = 0;
    for (const QChar c : t) {
        run = c == QLatin1Char('`') ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    const QString fence(longest + 1, QLatin1Char('`'));
    const bool pad = t.startsWith(QLatin1Char('`')) || t.endsWith(QLatin1Char('`'));
    return fence + (pad ? QStringLiteral(" ") : QString()) + t + (pad ? QStringLiteral(" ") : QString()) + fence;
}

QString markdown(const ReportText& text, bool tableCell = false)
{
    QString out;
    for (const auto& s : text) {
        switch (s.style) {
            case ReportSpan::Style::Plain:
                out += markdownEscape(s.text, tableCell);
                break;
            case ReportSpan::Style::Strong:
                out += QLatin1String("**") + markdownEscape(s.text, tableCell) + QLatin1String("**");
                break;
            case ReportSpan::Style::Code:
                // GFM splits table cells at `|` even inside a code span; its escape works there too.
                out += tableCell ? markdownCode(s.text).replace(QLatin1String("|"), QLatin1String("\\|"))
                                 : markdownCode(s.text);
                break;
        }
    }
    return out;
}

QString html(const ReportText& text)
{
    QString out;
    for (const auto& s : text) {
        const QString t = oneLine(s.text).toHtmlEscaped();
        switch (s.style) {
            case ReportSpan::Style::Plain:
                out += t;
                break;
            case ReportSpan::Style::Strong:
                out += QLatin1String("<strong>") + t + QLatin1String("</strong>");
                break;
            case ReportSpan::Style::Code:
                out += QLatin1String("<code>") + t + QLatin1String("</code>");
                break;
        }
    }
    return out;
}

// A relative path as a URL reference: each segment percent-encoded, the slashes kept.
QString urlPath(const QString& path)
{
    return QString::fromLatin1(QUrl::toPercentEncoding(path, "/"));
}

constexpr const char* kStyle =
    "body{font-family:'DejaVu Sans',system-ui,sans-serif;line-height:1.45;max-width:72em;margin:2em auto;"
    "padding:0 1.5em;color:#212529;background:#fbfbfa}"
    "h1,h2,h3,h4{line-height:1.2}"
    "table{border-collapse:collapse;margin:1em 0}"
    "th,td{border:1px solid #c8ccd0;padding:.3em .6em;text-align:left;vertical-align:top}"
    "th{background:#eef0f2}"
    "code,pre{font-family:'DejaVu Sans Mono',monospace;background:#eef0f2}"
    "code{padding:0 .2em}pre{padding:.6em .8em;overflow-x:auto}"
    "figure{margin:1.5em 0}img{max-width:100%;height:auto;border:1px solid #dddfe2}"
    "figcaption{color:#6c757d;margin-top:.3em}";

}  // namespace

ReportDocument::ReportDocument(const QString& title) : title_(title) {}

void ReportDocument::heading(int level, const QString& text)
{
    Block b;
    b.kind = Block::Kind::Heading;
    b.level = std::clamp(level, 2, 4);  // level 1 is the document's title
    b.items = {ReportText{plain(text)}};
    blocks_.push_back(std::move(b));
}

void ReportDocument::paragraph(const ReportText& text)
{
    Block b;
    b.kind = Block::Kind::Paragraph;
    b.items = {text};
    blocks_.push_back(std::move(b));
}

void ReportDocument::codeBlock(const QString& text)
{
    Block b;
    b.kind = Block::Kind::Code;
    b.text = text;
    blocks_.push_back(std::move(b));
}

void ReportDocument::bulletList(const std::vector<ReportText>& items)
{
    Block b;
    b.kind = Block::Kind::List;
    b.items = items;
    blocks_.push_back(std::move(b));
}

void ReportDocument::table(const QStringList& header, const std::vector<std::vector<ReportText>>& rows)
{
    Block b;
    b.kind = Block::Kind::Table;
    b.header = header;
    b.rows = rows;
    for (auto& r : b.rows) r.resize(static_cast<std::size_t>(header.size()));
    blocks_.push_back(std::move(b));
}

void ReportDocument::table(const QStringList& header, const std::vector<QStringList>& rows)
{
    std::vector<std::vector<ReportText>> typed;
    typed.reserve(rows.size());
    for (const auto& r : rows) {
        std::vector<ReportText> cells;
        for (const auto& c : r) cells.push_back(ReportText{plain(c)});
        typed.push_back(std::move(cells));
    }
    table(header, typed);
}

void ReportDocument::figure(const QString& path, const QString& caption)
{
    Block b;
    b.kind = Block::Kind::Figure;
    b.text = path;
    b.caption = caption;
    blocks_.push_back(std::move(b));
}

QString ReportDocument::toMarkdown() const
{
    QString md = QLatin1String("# ") + markdownEscape(title_) + QLatin1String("\n");
    for (const auto& b : blocks_) {
        md += QLatin1Char('\n');
        switch (b.kind) {
            case Block::Kind::Heading:
                md += QString(b.level, QLatin1Char('#')) + QLatin1Char(' ') + markdown(b.items.front()) +
                      QLatin1Char('\n');
                break;
            case Block::Kind::Paragraph:
                md += markdownEscapeLineStart(markdown(b.items.front())) + QLatin1Char('\n');
                break;
            case Block::Kind::Code: {
                int longest = 0, run = 0;
                for (const QChar c : b.text) {
                    run = c == QLatin1Char('`') ? run + 1 : 0;
                    longest = std::max(longest, run);
                }
                const QString fence(std::max(3, longest + 1), QLatin1Char('`'));
                md += fence + QLatin1Char('\n') + b.text + QLatin1Char('\n') + fence + QLatin1Char('\n');
                break;
            }
            case Block::Kind::List:
                for (const auto& item : b.items) md += QLatin1String("- ") + markdown(item) + QLatin1Char('\n');
                break;
            case Block::Kind::Table: {
                QStringList head, rule;
                for (const auto& h : b.header) {
                    head << markdownEscape(h, true);
                    rule << QStringLiteral("---");
                }
                md += QLatin1String("| ") + head.join(QLatin1String(" | ")) + QLatin1String(" |\n");
                md += QLatin1Char('|') + rule.join(QLatin1Char('|')) + QLatin1String("|\n");
                for (const auto& r : b.rows) {
                    QStringList cells;
                    for (const auto& c : r) cells << markdown(c, true);
                    md += QLatin1String("| ") + cells.join(QLatin1String(" | ")) + QLatin1String(" |\n");
                }
                break;
            }
            case Block::Kind::Figure:
                md += QLatin1String("![") + markdownEscape(b.caption) + QLatin1String("](") + urlPath(b.text) +
                      QLatin1String(")\n");
                break;
        }
    }
    return md;
}

QString ReportDocument::toHtml() const
{
    QString h = QLatin1String("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>") +
                oneLine(title_).toHtmlEscaped() + QLatin1String("</title>\n<style>") + QLatin1String(kStyle) +
                QLatin1String("</style>\n</head>\n<body>\n<h1>") + oneLine(title_).toHtmlEscaped() +
                QLatin1String("</h1>\n");
    for (const auto& b : blocks_) {
        switch (b.kind) {
            case Block::Kind::Heading:
                h += QString("<h%1>%2</h%1>\n").arg(b.level).arg(html(b.items.front()));
                break;
            case Block::Kind::Paragraph:
                h += QLatin1String("<p>") + html(b.items.front()) + QLatin1String("</p>\n");
                break;
            case Block::Kind::Code:
                h += QLatin1String("<pre><code>") + b.text.toHtmlEscaped() + QLatin1String("</code></pre>\n");
                break;
            case Block::Kind::List:
                h += QLatin1String("<ul>\n");
                for (const auto& item : b.items) h += QLatin1String("<li>") + html(item) + QLatin1String("</li>\n");
                h += QLatin1String("</ul>\n");
                break;
            case Block::Kind::Table:
                h += QLatin1String("<table>\n<thead><tr>");
                for (const auto& c : b.header) h += QLatin1String("<th>") + c.toHtmlEscaped() + QLatin1String("</th>");
                h += QLatin1String("</tr></thead>\n<tbody>\n");
                for (const auto& r : b.rows) {
                    h += QLatin1String("<tr>");
                    for (const auto& c : r) h += QLatin1String("<td>") + html(c) + QLatin1String("</td>");
                    h += QLatin1String("</tr>\n");
                }
                h += QLatin1String("</tbody>\n</table>\n");
                break;
            case Block::Kind::Figure: {
                const QString caption = oneLine(b.caption).toHtmlEscaped();
                h += QLatin1String("<figure><img src=\"") + urlPath(b.text).toHtmlEscaped() +
                     QLatin1String("\" alt=\"") + caption + QLatin1String("\"><figcaption>") + caption +
                     QLatin1String("</figcaption></figure>\n");
                break;
            }
        }
    }
    h += QLatin1String("</body>\n</html>\n");
    return h;
}

}  // namespace hsmc::report
