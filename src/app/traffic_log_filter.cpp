#include <algorithm>

#include <QRegularExpression>

#include <deltalab/app/traffic_log_filter.h>
#include <deltalab/app/traffic_log_model.h>

#include "changed.h"

namespace deltalab::app {

TrafficLogFilter::TrafficLogFilter(QObject* parent)
    : QSortFilterProxyModel(parent) {}

void TrafficLogFilter::setFunctionCode(int functionCode) {
    if (changeTo(m_functionCode, functionCode)) {
        invalidateFilter();
    }
}

void TrafficLogFilter::setErrorsOnly(bool errorsOnly) {
    if (changeTo(m_errorsOnly, errorsOnly)) {
        invalidateFilter();
    }
}

void TrafficLogFilter::setText(const QString& text) {
    const QString trimmed = text.trimmed();
    if (trimmed == m_text) {
        return;
    }
    m_text = trimmed;
    m_addresses.reset();
    static const QRegularExpression range(QStringLiteral(R"(^(\d+)\s*(?:-\s*(\d+))?$)"));
    const QRegularExpressionMatch m = range.match(m_text);
    if (m.hasMatch()) {
        const int first = m.captured(1).toInt();
        const int last = m.captured(2).isEmpty() ? first : m.captured(2).toInt();
        m_addresses = std::make_pair(std::min(first, last), std::max(first, last));
    }
    invalidateFilter();
}

bool TrafficLogFilter::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    const QAbstractItemModel* model = sourceModel();
    const QModelIndex first = model->index(sourceRow, 0, sourceParent);
    if (m_functionCode != 0 &&
        model->data(first, TrafficLogModel::FunctionCodeRole).toInt() != m_functionCode) {
        return false;
    }
    if (m_errorsOnly && !model->data(first, TrafficLogModel::ErrorRole).toBool()) {
        return false;
    }
    if (m_text.isEmpty()) {
        return true;
    }
    if (m_addresses) {
        const int address = model->data(first, TrafficLogModel::AddressRole).toInt();
        const int count = model->data(first, TrafficLogModel::CountRole).toInt();
        const int last = address + std::max(count, 1) - 1;
        return address <= m_addresses->second && last >= m_addresses->first;
    }
    for (int column :
         {TrafficLogModel::Function, TrafficLogModel::Values, TrafficLogModel::Result}) {
        const QString cell = model->data(model->index(sourceRow, column, sourceParent)).toString();
        if (cell.contains(m_text, Qt::CaseInsensitive)) {
            return true;
        }
    }
    return false;
}

} // namespace deltalab::app
