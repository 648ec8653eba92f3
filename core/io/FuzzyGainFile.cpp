// SPDX-License-Identifier: MIT
#include "io/FuzzyGainFile.h"

#include "io/FisFormat.h"
#include "io/FllFormat.h"
#include "io/FuzzyText.h"
#include "model/Format.h"

#include <cctype>

namespace hsmc::core {

namespace {
bool equalsIgnoringCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}
}  // namespace

std::optional<FuzzyFileFormat> FuzzyGainFile::formatFromName(std::string_view name)
{
    if (equalsIgnoringCase(name, "fis")) return FuzzyFileFormat::Fis;
    if (equalsIgnoringCase(name, "fll")) return FuzzyFileFormat::Fll;
    return std::nullopt;
}

std::optional<FuzzyFileFormat> FuzzyGainFile::formatFromPath(std::string_view path)
{
    const std::size_t dot = path.rfind('.');
    const std::size_t slash = path.find_last_of("/\\");
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return std::nullopt;
    return formatFromName(path.substr(dot + 1));
}

std::optional<FuzzyFileFormat> FuzzyGainFile::sniff(std::string_view text)
{
    for (std::string_view raw : FuzzyText::lines(text)) {
        const std::string_view l = FuzzyText::trim(raw);
        if (l.empty() || l.front() == '#' || l.front() == '%' || l.substr(0, 2) == "//") continue;
        if (l == "[System]") return FuzzyFileFormat::Fis;
        if (l.substr(0, 7) == "Engine:") return FuzzyFileFormat::Fll;
        return std::nullopt;
    }
    return std::nullopt;
}

std::string_view FuzzyGainFile::name(FuzzyFileFormat format)
{
    return format == FuzzyFileFormat::Fis ? "fis" : "fll";
}

std::optional<std::string> FuzzyGainFile::write(const FuzzyParams& fuzzy, double sScale, FuzzyFileFormat format,
                                                std::string* error)
{
    auto model = FuzzyGainExchange::toModel(fuzzy, sScale, format, error);
    if (!model) return std::nullopt;
    model->description = "HSMC Lab, HRFSMC switching gain eta(S_n): S_scale = " + num(sScale) +
                         " (the input range), k1 = " + num(fuzzy.k1) +
                         " (the output range); set j peaks at S_scale*p_j, its constant is k1*y_j";
    return format == FuzzyFileFormat::Fis ? FisFormat::write(*model) : FllFormat::write(*model);
}

FuzzyGainImport FuzzyGainFile::read(std::string_view text, FuzzyFileFormat format)
{
    auto parsed = format == FuzzyFileFormat::Fis ? FisFormat::read(text) : FllFormat::read(text);
    if (auto* problem = std::get_if<FuzzyFileProblem>(&parsed)) {
        FuzzyGainImport refused;
        refused.problem = *problem;
        return refused;
    }
    return FuzzyGainExchange::fromModel(std::get<FuzzySystemModel>(parsed));
}

}  // namespace hsmc::core
