#include <QBrush>
#include <QColor>

#include <deltalab/app/point_table_model.h>

namespace deltalab::app {

namespace {

QString number(double v) {
    const QString s = QString::number(v, 'f', 3);
    return s == QLatin1String("-0.000") ? QStringLiteral("0.000") : s;
}

} // namespace

PointTableModel::PointTableModel(const core::DeltaKinematics& kinematics, QObject* parent)
    : QAbstractTableModel(parent)
    , m_kinematics(kinematics) {}

int PointTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_points.size());
}

int PointTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant PointTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole) {
        return {};
    }
    if (orientation == Qt::Vertical) {
        return section + 1;
    }
    static const char* const kNames[ColumnCount] = {"Point",    "A1 [°]",   "A2 [°]",   "A3 [°]",
                                                    "V1 [°/s]", "V2 [°/s]", "V3 [°/s]", "X [mm]",
                                                    "Y [mm]",   "Z [mm]"};
    return section >= 0 && section < ColumnCount ? QString::fromUtf8(kNames[section]) : QVariant();
}

Qt::ItemFlags PointTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() < X) {
        f |= Qt::ItemIsEditable;
    }
    return f;
}

QVariant PointTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const auto row = static_cast<std::size_t>(index.row());
    const core::TaughtPoint& p = m_points[row];
    const int c = index.column();
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        if (c == Label) {
            return QString::fromStdString(p.label);
        }
        if (c >= A1 && c <= A3) {
            return role == Qt::EditRole ? QVariant(p.anglesDeg[c - A1])
                                        : QVariant(number(p.anglesDeg[c - A1]));
        }
        if (c >= V1 && c <= V3) {
            return role == Qt::EditRole ? QVariant(p.speedsDegPerS[c - V1])
                                        : QVariant(number(p.speedsDegPerS[c - V1]));
        }
        const core::PointCheck check = core::PointList::checkPoint(p, m_kinematics, row);
        if (!check.fk.ok()) {
            return QStringLiteral("—");
        }
        return number(check.fk.position[c - X]);
    }
    if (role == Qt::TextAlignmentRole && c != Label) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role == Qt::BackgroundRole) {
        if (index.row() == m_activeRow) {
            return QBrush(QColor(255, 236, 139)); // the row being replayed
        }
        if (!core::PointList::checkPoint(p, m_kinematics, row).ok()) {
            return QBrush(QColor(255, 205, 205));
        }
    }
    if (role == Qt::ToolTipRole) {
        const core::PointCheck check = core::PointList::checkPoint(p, m_kinematics, row);
        if (!check.ok()) {
            return QString::fromStdString(check.message);
        }
    }
    return {};
}

bool PointTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole || index.column() >= X) {
        return false;
    }
    const auto row = static_cast<std::size_t>(index.row());
    core::TaughtPoint p = m_points[row];
    const int c = index.column();
    const QString name = headerData(c, Qt::Horizontal).toString();
    const QString where = QString::fromStdString(p.label);
    if (c == Label) {
        const QString text = value.toString().trimmed();
        if (text.isEmpty() || text.contains('\n') || text.contains('\r')) {
            emit editRefused(tr("%1: a point's name is one line of text, not empty; it keeps "
                                "its name.")
                                 .arg(where));
            return false;
        }
        p.label = text.toStdString();
    } else {
        // A non-number or a negative speed is refused, and said: the cell keeps its value.
        const QString typed = value.toString().trimmed();
        bool ok = false;
        const double v = QString(typed).replace(',', '.').toDouble(&ok);
        const QString kept = data(index, Qt::DisplayRole).toString();
        if (!ok || !std::isfinite(v)) {
            emit editRefused(tr("%1 %2: \"%3\" is not a number; the cell keeps %4.")
                                 .arg(where, name, typed.left(40), kept));
            return false;
        }
        if (c >= V1 && v < 0.0) {
            emit editRefused(
                tr("%1 %2: a speed is not negative; the cell keeps %3.").arg(where, name, kept));
            return false;
        }
        if (c <= A3) {
            p.anglesDeg[c - A1] = v;
        } else {
            p.speedsDegPerS[c - V1] = v;
        }
    }
    m_points.replace(row, p);
    emit dataChanged(this->index(index.row(), 0), this->index(index.row(), ColumnCount - 1));
    changed();
    return true;
}

void PointTableModel::setPoints(const core::PointList& points) {
    beginResetModel();
    m_points = points;
    m_activeRow = -1;
    endResetModel();
    setModified(false);
}

int PointTableModel::appendPose(const core::JointAngles& anglesDeg,
                                const Eigen::Vector3d& speedsDegPerS) {
    const int row = rowCount();
    beginInsertRows({}, row, row);
    m_points.add({m_points.nextLabel(), anglesDeg, speedsDegPerS});
    endInsertRows();
    changed();
    return row;
}

bool PointTableModel::removeRow(int row) {
    if (row < 0 || row >= rowCount()) {
        return false;
    }
    beginRemoveRows({}, row, row);
    m_points.remove(static_cast<std::size_t>(row));
    endRemoveRows();
    changed();
    return true;
}

bool PointTableModel::moveRow(int row, int delta) {
    const int target = row + delta;
    if ((delta != 1 && delta != -1) || row < 0 || row >= rowCount() || target < 0 ||
        target >= rowCount()) {
        return false;
    }
    // beginMoveRows wants the destination as "insert before": one past the target when moving down.
    beginMoveRows({}, row, row, {}, delta > 0 ? target + 1 : target);
    if (delta > 0) {
        m_points.moveDown(static_cast<std::size_t>(row));
    } else {
        m_points.moveUp(static_cast<std::size_t>(row));
    }
    endMoveRows();
    changed();
    return true;
}

bool PointTableModel::touchUp(int row, const core::JointAngles& anglesDeg) {
    if (row < 0 || row >= rowCount()) {
        return false;
    }
    m_points.touchUp(static_cast<std::size_t>(row), anglesDeg);
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
    changed();
    return true;
}

void PointTableModel::setKinematics(const core::DeltaKinematics& kinematics) {
    m_kinematics = kinematics;
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    }
}

void PointTableModel::setActiveRow(int row) {
    const int old = m_activeRow;
    m_activeRow = row;
    for (int r : {old, row}) {
        if (r >= 0 && r < rowCount()) {
            emit dataChanged(index(r, 0), index(r, ColumnCount - 1), {Qt::BackgroundRole});
        }
    }
}

void PointTableModel::setModified(bool modified) {
    if (modified != m_modified) {
        m_modified = modified;
        emit modifiedChanged(modified);
    }
}

void PointTableModel::changed() {
    setModified(true);
}

} // namespace deltalab::app
