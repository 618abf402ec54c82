#pragma once

/// VirtualRobotWindow: the virtual robot's lab panel, for the embedded robot or any deltasim,
/// through the parameter registers (docs/register-map.md) — tabs as in the original lab:
/// Status (time factor, reached tolerance and settling, default speeds, accelerations, drive
/// and gravity enable; below them RobotStatusPanel: the joint speeds and Local control), Mass
/// (LA1–LA3, LB1–LB3, the platform), Motor 1, Motor 2 and Motor 3 (each joint's own motor and
/// gearbox), PID (Kp, Ki, Kd per joint), and Faults.
///
/// The pages are generated from the register table (core/register_table.h): every row of a
/// page becomes a field — an editor for what a student may write (a spin box for a float,
/// check boxes for a register of bits or an on/off value), a label for what only the robot or
/// an instructor sets — with the row's name, unit and meaning (tooltip), a column per joint
/// for per-joint rows; the registers to read are the table's spans of those rows. A parameter
/// added to the table appears here with no change to this window.
///
/// Every parameter is read when the link connects (and on Read): the spans of the pages' rows,
/// one FC03 each; the first (the PID gains on) must answer, the others may be missing on a
/// smaller robot. Editing a field marks it; Apply writes each changed field on its own (a
/// float is two registers, written whole in the link's word order), then reads everything
/// again. The robot is the judge of a value: the editors take any number, and a write the
/// robot refuses (a Modbus exception) stays in its field, marked red, with the reason in the
/// field's tooltip and the status line.
///
/// Faults are read-only over Modbus, so that a trainee's pendant cannot switch an exercise
/// off: the tab shows them and says how to set them (deltasim flags or its config file). For
/// the embedded robot only, the faults the model holds (stalled motor, stuck sensor, encoder
/// noise) can be changed in the instructor's box: RobotSession::setEmbeddedValues() sets them
/// with the instructor's rights, and the panel reads the registers back.
///
/// Against a robot without the parameter block (the original lab robot's map, or a server whose
/// registers 100… are not DeltaLab's) the panel says it is unavailable and why.
///
/// Threading: GUI thread only. Reads and writes are RobotLink requests answered by its queued
/// signals; the embedded robot is reached only through RobotSession's embedded-robot calls,
/// whose answers come back queued to the GUI thread. Nothing here waits.

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QString>
#include <QVector>
#include <QWidget>

#include <deltalab/core/register_table.h>
#include <deltalab/link/link_types.h>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;

namespace Ui {
class VirtualRobotWindow;
}

namespace deltalab::app {

class RobotSession;
class RobotStatusPanel;

class VirtualRobotWindow : public QWidget {
    Q_OBJECT
public:
    enum class Availability {
        NotConnected, ///< no robot: nothing to show
        Reading,      ///< connected, parameters being read
        Available,    ///< parameters read: the panel works
        Unavailable,  ///< this robot has no (DeltaLab) parameter block: see statusText()
    };

    /// The session must outlive the window.
    explicit VirtualRobotWindow(RobotSession& session, QWidget* parent = nullptr);
    ~VirtualRobotWindow() override;

    Availability availability() const { return m_availability; }
    /// True while reads or writes are outstanding.
    bool isBusy() const { return !m_reads.empty() || !m_writes.empty(); }
    /// The status line's text: the outcome of the last Apply or Read (also what tests check).
    QString statusText() const;
    /// What the panel says about the robot at the top: which robot, or why it is unavailable.
    QString availabilityText() const;
    /// What the robot last reported at `address` (a float's first register, or a uint16
    /// register), or nothing before the first read or when it is not a known parameter.
    std::optional<double> robotValue(int address) const;
    /// The editor of the float parameter at `address` (nullptr for none), e.g. Kp of joint 1
    /// at core::regs::kParPid. Named "par<address>"; check boxes are "par<address>" (on/off)
    /// or "par<address>_<bit+1>", read-only labels "par<address>", the instructor's editors
    /// "instructor<address>".
    QDoubleSpinBox* editor(int address) const;
    /// Parameters edited and different from what the robot holds.
    int changedCount() const;
    /// The Status tab's joint speeds and local control.
    RobotStatusPanel* statusPanel() const { return m_statusPanel; }

public slots:
    /// Reads every parameter again (the editors follow, except fields whose write was refused).
    void reload();
    /// Writes the changed fields, then reads everything again.
    void apply();
    /// Puts the robot's values back into every editor.
    void revert();
    /// Embedded robot only: sets the model's faults (stalled motor, stuck sensor, encoder noise)
    /// from the Faults tab's instructor controls.
    void applyEmbeddedFaults();

signals:
    /// A complete read arrived and the editors show it.
    void parametersRead();
    /// Every write of an Apply was answered: `written` accepted, `refused` not.
    void applyFinished(int written, int refused);

private:
    /// One parameter a student may write: a float, or a register of bits / an on-off value.
    struct Field {
        const core::regs::RegisterInfo* row = nullptr;
        QDoubleSpinBox* spin = nullptr; ///< float and number fields
        std::vector<QCheckBox*> bits;   ///< bit fields: bit k of the register; on/off: one box
        std::optional<double> robot;    ///< as last read
        bool edited = false;            ///< the user changed the editor since the last read
        QString refused;                ///< why the robot refused the last write, or empty
    };
    /// A value shown, not edited: what the robot reports or the instructor sets.
    struct ReadOnly {
        const core::regs::RegisterInfo* row = nullptr;
        QLabel* label = nullptr;
    };
    /// An instructor's editor of the embedded robot (a value Modbus cannot change).
    struct InstructorField {
        const core::regs::RegisterInfo* row = nullptr;
        QComboBox* combo = nullptr;     ///< a value with named choices
        QDoubleSpinBox* spin = nullptr; ///< otherwise
    };

    /// A page of the register table in a tab's grid; `joint` 1–3 keeps only that joint's rows
    /// (a motor's tab), 0 all of them.
    struct PageGrid {
        core::regs::Page page;
        QGridLayout* grid;
        int joint;
    };
    /// Builds the fields of a page; returns the rows it shows.
    std::vector<const core::regs::RegisterInfo*> buildPage(const PageGrid& p);
    void addEditor(QGridLayout* grid, int row, int column, const core::regs::RegisterInfo& info);
    void addReadOnly(QGridLayout* grid, int row, const core::regs::RegisterInfo& info);
    void buildInstructorControls();
    Field* fieldAt(int address);
    const Field* fieldAt(int address) const;
    double editorValue(const Field& f) const;
    void setEditor(Field& f, double value);
    bool isChanged(const Field& f) const;
    void onEdited(Field& f);
    void markField(const Field& f);
    /// The value of `row` in the last complete read, if it was read.
    std::optional<double> registerValue(const core::regs::RegisterInfo& row) const;

    void onLinkStateChanged(link::LinkState state);
    void onHoldingRegistersRead(quint64 requestId, const QVector<quint16>& values, bool ok,
                                const QString& error);
    void onHoldingRegistersWritten(quint64 requestId, bool ok, int exceptionCode,
                                   const QString& error);
    void onEmbeddedRequestFinished(quint64 requestId, const QString& error);
    void finishRead();
    void setAvailability(Availability availability, const QString& text);
    void showReadOnly();
    void updateControls();
    void setStatus(const QString& text, bool error = false);

    RobotSession& m_session;
    std::unique_ptr<::Ui::VirtualRobotWindow> m_ui;
    std::vector<Field> m_fields; ///< built once: editors' signals find their field by address
    std::vector<ReadOnly> m_readOnly;
    std::vector<InstructorField> m_instructor;
    /// The spans read by reload(), the first one required.
    std::vector<core::regs::Span> m_spans;
    /// Every register of the last complete read: address → word.
    std::map<int, quint16> m_registers;

    Availability m_availability = Availability::NotConnected;
    bool m_loading = false; ///< filling editors: no "edited" marks
    /// Outstanding reads: request id → first address of the span.
    std::map<quint64, int> m_reads;
    std::map<int, QVector<quint16>> m_chunks; ///< answered spans of this read: first → words
    std::map<int, QString> m_readErrors;      ///< spans that could not be read: first → why
    /// Outstanding writes of an Apply: request id → field address.
    std::map<quint64, int> m_writes;
    int m_written = 0;
    int m_refused = 0;
    quint64 m_embeddedRequest = 0; ///< the instructor's values on their way, 0 for none
    RobotStatusPanel* m_statusPanel = nullptr;
};

} // namespace deltalab::app
