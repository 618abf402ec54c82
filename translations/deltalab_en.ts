<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>CommunicationWindow</name>
    <message>
        <source>Communication</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Embedded virtual robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>External robot (Modbus TCP)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IP address</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>127.0.0.1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poll interval [ms]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timeout [ms]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Float word order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ControlWindow</name>
    <message>
        <source>Control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α1 [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V1 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α2 [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V2 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α3 [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V3 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x — y — z —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vel1 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vel2 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vel3 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α1 — α2 — α3 —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot (actual)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angles [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>° per step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as P[n]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Append the current target to the Position table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys: Q/A, W/S, E/D jog axis 1, 2, 3 while held (click here first)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>DimensionsWindow</name>
    <message>
        <source>Dimensions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f — base side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side of the fixed (base) triangle: the motors sit at the middle of its sides.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e — effector side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side of the moving (effector) triangle: the forearms end at the middle of its sides.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rf — upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length of each upper arm, from the motor axis to the knee.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>re — forearm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length of each forearm (parallelogram), from the knee to the effector.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All joints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest motor angle of every joint (θ = 0 horizontal, positive down).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest motor angle of every joint (θ = 0 horizontal, positive down).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Different limits per joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest angle of joint 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest angle of joint 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest angle of joint 2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest angle of joint 2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lowest angle of joint 3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Highest angle of joint 3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace of these dimensions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampled from the dimensions above (before Apply), as a sanity check.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset to lab robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fill in the original lab robot: f 457, e 115, rf 112, re 232 mm, −20…89° (press Apply to use it).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compute with these dimensions from now on (every window), and remember them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Send to robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the applied dimensions and limits to the connected robot (holding 142–161, one request: a virtual robot takes all of them or none).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f, e: sides of the base and effector triangles; rf: upper arm; re: forearm; θ: motor angle from the horizontal, positive down.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>IoWindow</name>
    <message>
        <source>I/O</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot outputs RO[1..8]   (RO[1] = effector)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital outputs DO[1..16]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital inputs DI[1..16]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lamps show what the robot reports; a button asks the robot to toggle that output.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot connected.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>DeltaLab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Q</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cascade</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the user guide: the first lab step by step, and the instructor&apos;s sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Examples folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the folder of example programs (.ls) and point lists (.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About DeltaLab</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MonitorWindow</name>
    <message>
        <source>Monitor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze the plots; recording goes on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save every recorded sample (time, targets, actual angles, speeds)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a picture of the plots as shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the robot…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1 (not confirmed; read back to see what the robot holds)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not writable on this robot (exception 02, %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot refuses this value (exception 03, %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exception %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>TrafficLogWindow</name>
    <message>
        <source>Traffic log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Function</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only requests with this Modbus function code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only requests that failed: exceptions, timeouts, lost replies</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A register address or range (e.g. 100 or 100-201) shows the requests that touch it; other text is searched in the function, values and result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter: address (100-201) or text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze the table; new entries are kept and appear when you resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget every entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the rows shown (after the filters) to a CSV file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save CSV…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>VirtualRobotWindow</name>
    <message>
        <source>Virtual robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each of the three upper arms and forearms has this mass; the forearm&apos;s is split between its knee and its wrist. Gravity pulls on them when it is enabled (Status).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same DC motor and gearbox drive every joint (one set of registers).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position loop of each joint: the error in joint degrees gives the motor voltage (saturated at the motor&apos;s voltage). Apply, then jog or run a point and watch the step response in Monitor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Embedded robot (instructor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read every parameter from the robot again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put the robot&apos;s values back into the fields</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the changed fields to the robot, then read them back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::CommunicationWindow</name>
    <message>
        <source>Register map: DeltaLab (full)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Register map: original block only (reduced mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Embedded robot listening on 127.0.0.1:%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an IPv4 address (for example 192.0.2.10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the port must be 1…65535</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::ControlWindow</name>
    <message>
        <source>° per step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm per step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys: Q/A, W/S, E/D jog α1, α2, α3 while held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys: Q/A, W/S, E/D jog X, Y, Z while held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reported by this robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the target as %1 (row %2 of Position)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::DimensionsWindow</name>
    <message>
        <source>Not applied yet: press Apply to compute with these dimensions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>These are the dimensions the pendant computes with.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing reachable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 … %2 mm (height %3 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 L (cells of %2 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampled in %1 ms: %2 of %3 cells reachable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot connected: its own dimensions are not known.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot has only the original register block: it does not report its dimensions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the robot&apos;s dimensions…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not read the robot&apos;s dimensions: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot does not report its dimensions (registers %1–%2 are zero).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot refused the dimensions: exception %1 (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not send the dimensions: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>joint %1 limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sending the dimensions to the robot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot reports f %1, e %2, rf %3, re %4 mm, limits %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — matches the pendant&apos;s dimensions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — differs from the pendant&apos;s dimensions (%2).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::IoWindow</name>
    <message>
        <source>%1 as the robot reports it (coil %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Toggle %1 (write coil %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DI[%1] (discrete input %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected: all I/O available.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected to a robot with only the original register block: RO[2..8], DO and DI are not available.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing %1 %2…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OFF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 written %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing %1 %2 failed: %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::MainWindow</name>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, embedded robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector ON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot refused the target: exception %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The user guide is not installed. DeltaLab looked for it here:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Examples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The example programs are not installed. DeltaLab looked for them here:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No file manager could open the examples folder. The example programs and point lists are in:
%1
Open them from the Programming and Position windows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About DeltaLab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;DeltaLab %1&lt;/b&gt; — a teaching pendant for a delta robot.&lt;br&gt;Jog in Joint and World mode, teach and replay points, write TP-style programs, and drive any robot that speaks the DeltaLab Modbus TCP register map; the virtual robot is built in.&lt;br&gt;&lt;br&gt;Built with Qt %2, running on Qt %3.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::MonitorWindow</name>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angles: target (dashed) and actual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint speeds (actual)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ%1 target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ%1 actual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ω%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ω [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target θ %1 °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>    actual θ %1 °    ω %2 °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>    (this robot reports no actual angles)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>    (%n sample(s) recorded)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Display paused; recording goes on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the robot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not exported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Exported %n sample(s) to %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Exported the plot to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::PositionWindow</name>
    <message>
        <source>Position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load a point list from a CSV file (replaces the table)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the table to its CSV file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the table to a new CSV file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Append the robot&apos;s current pose as the next P[n]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the selected row up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the selected row down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace the selected row&apos;s angles with the robot&apos;s current pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Touch up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the robot to the selected row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay the list on the robot, each point waiting for &quot;position reached&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold before the next point (the move in progress finishes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue the replay from the next point not yet reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End the replay (nothing more is sent)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loops:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many times to run the whole list (0 = until stopped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forever</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v / %m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The point table has unsaved changes. Save them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open point list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the replay before loading another list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Loaded %n point(s) from %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Save point list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Saved %n point(s) to %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (modified)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 added: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 deleted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 touched up: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 not sent: not connected to a robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 not sent: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving to %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: not connected to a robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: the table is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: a replay is already running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pausing: the robot finishes the move to row %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot resume: the link to the robot is down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; moving to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link restored; %1. Resume continues.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. Resume continues.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the replay is paused until the link is back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay finished: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::ProgrammingWindow</name>
    <message>
        <source>Programming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the program from its first line (or resume it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Execute one statement, then pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Abort</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Override</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>untitled.ls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Registers&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Problems&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a problem to go to its line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The program has unsaved changes. Save them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Register</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a .ls program or type one; problems are listed as you type.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Problems&lt;/b&gt; — none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Problems&lt;/b&gt; (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Fix the %n problem(s) first (line %1).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Not connected to a robot: connect in the Communication window first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The program could not start (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>busy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused at line %1: Step executes it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stepping line %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused at line %1 (a move in progress finishes).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused at line %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>END reached: %n statement(s) executed.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (modified)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::RobotSession</name>
    <message>
        <source>Embedded robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::RobotView</name>
    <message>
        <source>Robot view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left-drag: orbit · right/middle-drag: pan · wheel: zoom · double click: reset the view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actual  </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actual pose cannot be drawn: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector ON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor: object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target  </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effector path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>workspace slices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw %1°  pitch %2°  %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>perspective</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>orthographic</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::RobotViewWindow</name>
    <message>
        <source>Robot view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look straight down (x right, y up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look from the front, along +y (x right, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look from the +x side (y right, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Isometric view from the front right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iso</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parallel projection instead of perspective</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orthographic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show outlines of horizontal slices of the reachable workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show a translucent ghost of the target pose while the robot moves to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw the path of the effector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget the effector path drawn so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link %1: showing the last known pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actual angles from the robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This robot reports no actual angles (original register map): showing the target</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::TrafficLogModel</name>
    <message>
        <source>raw: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Function</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Round trip [ms]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read coils</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read discrete inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read holding registers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read input registers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write single coil</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write single register</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write multiple coils</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write multiple registers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>function %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ok</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exception %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exception %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::TrafficLogWindow</name>
    <message>
        <source>All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save traffic log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Saved %n row(s) to %1.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2 entries shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; %1 older ones dropped (buffer of %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; paused, %1 new waiting</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::UserGuideWindow</name>
    <message>
        <source>DeltaLab user guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contents</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::VirtualRobotWindow</name>
    <message>
        <source>Time factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated seconds per real second: 1 real time, more is faster, 0 instant (no dynamics). Read-only: deltasim --speed F or --instant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive powered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drive enable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, joint %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop the connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot closes a connection instead of answering request N+1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reply delay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every reply leaves this much later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exceptions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This share of requests is answered with an exception</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exception code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The exception sent instead of an answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stalled motor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A jammed joint does not move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stuck sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The effector sensor ignores the objects on the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Encoder noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uniform noise on every measured angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faults are read-only over Modbus (holding 190–196), so that a pendant cannot switch an exercise off. Set them when the robot starts: deltasim --drop-after N --delay-ms MS --exception-rate F --exception-code C --stall-motor K --encoder-noise DEG --stuck-sensor on|off, or the &quot;faults&quot; section of deltasim --config FILE.json (docs/register-map.md).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>joint 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>joint 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>joint 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stuck off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stuck on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply to the embedded robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sets these three now. The connection faults (drop, delay, exceptions) are fixed when the robot starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Encoder noise ±</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unavailable: this robot offers only the original lab robot&apos;s registers (holding 0–5, coils 0–2), so it has no parameters to show. The panel works with the embedded robot and any deltasim.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected: connect to the embedded robot or a deltasim (Communication).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the robot&apos;s parameters…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unavailable: this robot has no virtual-robot parameters at holding 100–181 (%1). The panel works with the embedded robot and any deltasim.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>short answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unavailable: holding 118–135 (the motor constants) read as zero, so registers 100… of this robot are not a DeltaLab parameter block.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the embedded virtual robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot at %1:%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters of %1, read at %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>— (not reported: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>instant (no dynamics)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 (real time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 × real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>after %1 requests</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ‰ of requests</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>joint %1 jammed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>± %1 deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to apply: no field differs from the robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Writing %n parameter(s)…</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Applied %n parameter(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 refused. %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faults can be changed here only on the embedded robot; start a deltasim with the fault flags instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faults of the embedded robot set.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The embedded robot refused the faults: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
