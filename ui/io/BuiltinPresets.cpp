// SPDX-License-Identifier: MIT
#include "BuiltinPresets.h"

#include "BoundedReader.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <map>
#include <string>

namespace hsmc::io {

QStringList BuiltinPresets::paths()
{
    // Menu order: the default first, then the paper's cases, then the paper-like variants, then the
    // baselines.
    return {
        QStringLiteral(":/presets/pendubot-paper-k1-0.01.json"),
        QStringLiteral(":/presets/pendubot-paper-k1-5.json"),
        QStringLiteral(":/presets/pendubot-paper-like-k1-0.01.json"),
        QStringLiteral(":/presets/pendubot-paper-like-k1-5.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-k1-0.01.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-k1-5.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-like-k1-0.01.json"),
        QStringLiteral(":/presets/cart-double-pendulum-paper-like-k1-5.json"),
        QStringLiteral(":/presets/pendubot-realistic-k1-0.01.json"),
        QStringLiteral(":/presets/cart-double-pendulum-realistic-k1-0.01.json"),
        // The baseline controllers, each next to HRSMC.
        QStringLiteral(":/presets/pendubot-lqr.json"),
        QStringLiteral(":/presets/pendubot-smc.json"),
        QStringLiteral(":/presets/pendubot-super-twisting.json"),
        QStringLiteral(":/presets/cart-double-pendulum-lqr.json"),
        QStringLiteral(":/presets/cart-double-pendulum-smc.json"),
        QStringLiteral(":/presets/cart-double-pendulum-super-twisting.json"),
        QStringLiteral(":/presets/cart-pole-default.json"),
        QStringLiteral(":/presets/furuta-pendulum-default.json"),
        QStringLiteral(":/presets/cart-triple-pendulum-default-k1-0.01.json"),
    };
}

QString BuiltinPresets::defaultPath()
{
    return paths().front();
}

QString BuiltinPresets::defaultFor(std::string_view plantId)
{
    // The files are compiled in and never change while the program runs: read each plant id once.
    static const std::map<std::string, QString, std::less<>> first = [] {
        std::map<std::string, QString, std::less<>> m;
        for (const QString& path : paths()) {
            const auto bytes = BoundedReader::read(path, {});
            if (!bytes) continue;
            const QString id = QJsonDocument::fromJson(*bytes)
                                   .object()
                                   .value(QStringLiteral("plant"))
                                   .toObject()
                                   .value(QStringLiteral("id"))
                                   .toString();
            if (!id.isEmpty()) m.try_emplace(id.toStdString(), path);
        }
        return m;
    }();
    const auto it = first.find(plantId);
    return it == first.end() ? QString() : it->second;
}

}  // namespace hsmc::io
