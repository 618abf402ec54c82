#pragma once

/// How a window that reads and writes holding registers listens to the link: its link-state
/// handler and its replies to readHoldingRegisters() / writeHoldingRegisters().

#include <QObject>
#include <QString>
#include <QVector>

#include <deltalab/link/robot_link.h>

namespace deltalab::app {

template <typename Window>
void connectRegisterReplies(link::RobotLink& robotLink, Window* window,
                            void (Window::*onState)(link::LinkState),
                            void (Window::*onRead)(quint64, const QVector<quint16>&, bool,
                                                   const QString&),
                            void (Window::*onWritten)(quint64, bool, int, const QString&)) {
    QObject::connect(
        &robotLink, &link::RobotLink::stateChanged, window,
        [window, onState](link::LinkState state, const QString&) { (window->*onState)(state); });
    QObject::connect(&robotLink, &link::RobotLink::holdingRegistersRead, window, onRead);
    QObject::connect(&robotLink, &link::RobotLink::holdingRegistersWritten, window, onWritten);
}

} // namespace deltalab::app
