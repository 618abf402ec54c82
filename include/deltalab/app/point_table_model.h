#pragma once

/// PointTableModel: the Position window's table over core::PointList — Point, A1..A3, V1..V3
/// editable, X, Y, Z read-only (forward kinematics of the row's angles). Edits are checked:
/// a non-number is refused with editRefused(reason), an unreachable row is shown in red with
/// the reason as tooltip.
/// GUI thread only.

#include <QAbstractTableModel>

#include <deltalab/core/delta_kinematics.h>
#include <deltalab/core/point_list.h>

namespace deltalab::app {

class PointTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Label, A1, A2, A3, V1, V2, V3, X, Y, Z, ColumnCount };

    explicit PointTableModel(const core::DeltaKinematics& kinematics, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    const core::PointList& points() const { return m_points; }
    /// Replaces the whole list (after a successful load); clears the modified flag.
    void setPoints(const core::PointList& points);
    /// Appends a point labelled P[n] (the next free number); returns its row.
    int appendPose(const core::JointAngles& anglesDeg, const Eigen::Vector3d& speedsDegPerS);
    bool removeRow(int row);
    bool moveRow(int row, int delta);
    bool touchUp(int row, const core::JointAngles& anglesDeg);
    /// Recomputes X, Y, Z and the checks with new kinematics (geometry changed).
    void setKinematics(const core::DeltaKinematics& kinematics);

    /// Row being replayed, highlighted; −1 for none.
    void setActiveRow(int row);
    int activeRow() const { return m_activeRow; }

    bool isModified() const { return m_modified; }
    void setModified(bool modified);

signals:
    void modifiedChanged(bool modified);
    /// An edit was refused (not a number, a negative speed, an empty name): `reason` says
    /// which cell, why, and what it keeps.
    void editRefused(const QString& reason);

private:
    void changed();

    core::DeltaKinematics m_kinematics;
    core::PointList m_points;
    int m_activeRow = -1;
    bool m_modified = false;
};

} // namespace deltalab::app
