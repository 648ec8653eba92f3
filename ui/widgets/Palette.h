#pragma once
// The lab's colours in one place, so the animation, the fuzzy editor and the plots agree.
// Chosen for a projector: dark ink on a light ground, saturated accents (matplotlib's tab10,
// which students already know from papers), nothing that relies on subtle tints.
#include "control/ControllerKind.h"

#include <QColor>

namespace hsmc::ui::palette {

/// A controller's colour (its one home is core's ControllerKind, as 0xRRGGBB).
inline QColor laneColour(const core::ControllerKind& kind)
{
    return QColor(QRgb{kind.rgb});  // QColor(QRgb) ignores the alpha byte: opaque
}

inline QColor hrsmc()
{
    return QColor(0x1f, 0x77, 0xb4);
}  ///< HRSMC blue
inline QColor hrfsmc()
{
    return QColor(0xff, 0x7f, 0x0e);
}  ///< HRFSMC orange
inline QColor effort()
{
    return QColor(0xd6, 0x27, 0x28);
}  ///< control effort arrow/arc (red)
inline QColor ink()
{
    return QColor(0x21, 0x25, 0x29);
}  ///< text, outlines
inline QColor mutedInk()
{
    return QColor(0x6c, 0x75, 0x7d);
}
inline QColor ground()
{
    return QColor(0xfb, 0xfb, 0xfa);
}  ///< widget background
inline QColor track()
{
    return QColor(0x49, 0x50, 0x57);
}
inline QColor reference()
{
    return QColor(0x9a, 0xa0, 0xa6);
}  ///< dashed upright line
inline QColor grid()
{
    return QColor(0xdd, 0xdf, 0xe2);
}
inline QColor warning()
{
    return QColor(0xc6, 0x28, 0x28);
}

/// Seven distinguishable colours for the fuzzy sets A..G (a colour-blind-safe sequence that
/// runs cool → neutral → warm, mirroring the symmetric rule table around D).
inline QColor fuzzySet(int j)
{
    static const QColor sets[7] = {QColor(0x3b, 0x4c, 0xc0), QColor(0x44, 0x8b, 0xd6), QColor(0x2a, 0xa1, 0x98),
                                   QColor(0x55, 0x55, 0x55), QColor(0x9a, 0x8a, 0x1c), QColor(0xe0, 0x7b, 0x2a),
                                   QColor(0xb4, 0x04, 0x26)};
    return sets[j < 0 ? 0 : (j > 6 ? 6 : j)];
}

}  // namespace hsmc::ui::palette
