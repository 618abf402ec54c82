#include <QCoreApplication>
#include <QSettings>

#include <deltalab/app/app_settings.h>
#include <deltalab/app/robot_choice.h>
#include <deltalab/app/robot_session.h>

namespace deltalab::app {

RobotChoice RobotChoice::load() {
    const QSettings s;
    RobotChoice c;
    c.embedded = s.value(settings::kCommEmbedded, settings::kDefaultEmbedded).toBool();
    c.link.host = s.value(settings::kCommHost, settings::kDefaultHost).toString();
    const int port = s.value(settings::kCommPort, settings::kDefaultPort).toInt();
    c.link.port = static_cast<quint16>(port >= 1 && port <= 65535 ? port : settings::kDefaultPort);
    const int unit = s.value(settings::kCommUnit, settings::kDefaultUnit).toInt();
    c.link.unitId = static_cast<quint8>(unit >= 0 && unit <= 255 ? unit : settings::kDefaultUnit);
    c.link.pollIntervalMs = s.value(settings::kCommPollMs, settings::kDefaultPollMs).toInt();
    c.link.timeoutMs = s.value(settings::kCommTimeoutMs, settings::kDefaultTimeoutMs).toInt();
    const int order = s.value(settings::kCommWordOrder, 0).toInt();
    c.link.wordOrder = order >= 0 && order <= static_cast<int>(core::regs::WordOrder::DCBA)
                           ? static_cast<core::regs::WordOrder>(order)
                           : core::regs::WordOrder::ABCD;
    return c;
}

void RobotChoice::save() const {
    QSettings s;
    s.setValue(settings::kCommEmbedded, embedded);
    s.setValue(settings::kCommHost, link.host);
    s.setValue(settings::kCommPort, link.port);
    s.setValue(settings::kCommUnit, link.unitId);
    s.setValue(settings::kCommPollMs, link.pollIntervalMs);
    s.setValue(settings::kCommTimeoutMs, link.timeoutMs);
    s.setValue(settings::kCommWordOrder, static_cast<int>(link.wordOrder));
}

void RobotChoice::connect(RobotSession& session) const {
    if (embedded) {
        session.connectEmbedded(link);
    } else {
        session.connectExternal(link);
    }
}

QString RobotChoice::describe() const {
    if (embedded) {
        return QCoreApplication::translate("RobotChoice", "the embedded virtual robot");
    }
    const QString host = link.host.contains(QLatin1Char(':'))
                             ? QStringLiteral("[%1]").arg(link.host) // an IPv6 literal
                             : link.host;
    return QCoreApplication::translate("RobotChoice", "the external robot at %1:%2")
        .arg(host)
        .arg(link.port);
}

} // namespace deltalab::app
