#pragma once

/// QSettings keys and their defaults, in one place (docs/design.md §2.2 rule 8). Values are read
/// where they are used, with the default from here; nothing is cached globally.

#include <QString>

namespace deltalab::app::settings {

inline const QString kOrganization = QStringLiteral("DeltaLab");
inline const QString kApplication = QStringLiteral("DeltaLab");

// Main window
inline const QString kMainGeometry = QStringLiteral("main/geometry");
inline const QString kMainState = QStringLiteral("main/state");
/// Prefix of each subwindow's saved geometry and visibility: "windows/<objectName>/…".
inline const QString kWindowsGroup = QStringLiteral("windows");

// Communication
inline const QString kCommEmbedded = QStringLiteral("comm/embedded");
inline const QString kCommHost = QStringLiteral("comm/host");
inline const QString kCommPort = QStringLiteral("comm/port");
inline const QString kCommUnit = QStringLiteral("comm/unit");
inline const QString kCommPollMs = QStringLiteral("comm/pollMs");
inline const QString kCommTimeoutMs = QStringLiteral("comm/timeoutMs");
inline const QString kCommWordOrder = QStringLiteral("comm/wordOrder");
constexpr bool kDefaultEmbedded = true;
inline const QString kDefaultHost = QStringLiteral("127.0.0.1");
constexpr int kDefaultPort = 502;
constexpr int kDefaultUnit = 1;
constexpr int kDefaultPollMs = 50;
constexpr int kDefaultTimeoutMs = 500;

// Dimensions (the geometry the pendant computes with)
inline const QString kGeometryGroup = QStringLiteral("geometry");

// Position
inline const QString kLastPointFile = QStringLiteral("position/lastFile");

// Control
inline const QString kJogStepDeg = QStringLiteral("control/jogStepDeg");
inline const QString kJogStepMm = QStringLiteral("control/jogStepMm");
constexpr double kDefaultJogStepDeg = 1.0;
constexpr double kDefaultJogStepMm = 2.0;

} // namespace deltalab::app::settings
