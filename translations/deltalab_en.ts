<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>CellPanel</name>
    <message>
        <source>Work cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The work cell the embedded robot stands in (deltasim --scene for another robot); choosing one starts it afresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every part back where the scene has it, the belt empty, the counters 0 (coil 11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parts (input 100–103)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placed in a bin:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>–</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dropped:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missed (off the belt):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Collisions:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Belt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part interval:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How fast the belt runs [mm/s]; Apply to the belt starts the cell afresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running time between two arriving parts [s]; Apply to the belt starts the cell afresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The embedded robot&apos;s belt takes this speed and part interval, and its cell starts afresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply to the belt</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ClassroomWindow</name>
    <message>
        <source>Classroom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open roster…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A CSV file of the class&apos;s robots: name,host,port per robot, or host,first port,count; an optional fourth column is the instructor port (or an offset such as +100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No roster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sort:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The order of the tiles: the roster&apos;s, or the robots that need you first (faulted, unreachable, held)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Roster order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faulted first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only idle for more than</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only the robots that have not moved for longer than this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select every robot shown (again: select none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fault Inject sets on the selected robots, through their instructor ports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inject</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the chosen fault on the selected robots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put every fault of the selected robots back to none (holding 190–197)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HOLD all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop every robot of the class where it is (coil 10 through each instructor port)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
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
    <message>
        <source>The virtual robot built into DeltaLab: it runs in the pendant on 127.0.0.1 and a free port, so no server is needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A robot reached over Modbus TCP at the IP address and port below: a lab server (deltasim), a PLC or another Modbus server</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IP address of the external robot (for example 192.0.2.10, or ::1 for IPv6); no host names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TCP port of the external robot: 502 is Modbus&apos;s own port, deltasim listens on 1502 and up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Modbus unit id (slave address, 0–255) the robot answers to; a lab server&apos;s robots answer 1. DeltaLab&apos;s server answers a wrong id with exception 0B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How often the pendant reads the robot&apos;s state [ms]: lower updates the lamps and plots faster and loads the network more</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How long a request may go unanswered before it counts as lost [ms]; after several in a row the link reconnects</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How a 32-bit float is split over two 16-bit registers. DeltaLab&apos;s robots use ABCD (high word first); some PLCs use another order, and a wrong one shows as impossible positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect with the settings above (they are remembered for the next start)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the connection to the robot</source>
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
        <source>Y [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z [mm]</source>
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
        <source>Keys: Q/A, W/S, E/D jog axis 1, 2, 3 while held (click here first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α1: angle of motor 1 [°], 0 = upper arm horizontal, positive swings it down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>−</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog α1 down by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle of motor 1 [°]; Enter sends it at once</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>+</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog α1 up by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed limit of motor 1 for this move [°/s]; 0 = the robot&apos;s default. Sent with the target (not by a robot with only the original register block)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α2: angle of motor 2 [°], 0 = upper arm horizontal, positive swings it down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog α2 down by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle of motor 2 [°]; Enter sends it at once</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog α2 up by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed limit of motor 2 for this move [°/s]; 0 = the robot&apos;s default. Sent with the target (not by a robot with only the original register block)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α3: angle of motor 3 [°], 0 = upper arm horizontal, positive swings it down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog α3 down by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle of motor 3 [°]; Enter sends it at once</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog α3 up by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed limit of motor 3 for this move [°/s]; 0 = the robot&apos;s default. Sent with the target (not by a robot with only the original register block)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the effector is for these angles (forward kinematics) [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X: effector x in the base frame [mm] (origin at the base centre, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog X down by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector x [mm]: stages the target; Move (or Enter) sends it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog X up by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y: effector y in the base frame [mm] (origin at the base centre, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog Y down by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector y [mm]: stages the target; Move (or Enter) sends it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog Y up by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z: effector z in the base frame [mm] (origin at the base centre, z up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog Z down by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effector z [mm]: stages the target; Move (or Enter) sends it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog Z up by the jog step every 50 ms; release to stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The motor angles the inverse kinematics finds for the staged x, y, z [°], shown before Move sends them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send the staged x, y, z to the robot (Enter in a field does the same); an unreachable pose is refused with the reason</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The target the robot acknowledged, read back from it (holding registers 0–5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far one jog step goes: degrees in Joint mode, millimetres in World mode (a held key or button steps every 50 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog speed override [%]: each jog step is this share of the jog step, so 50 % jogs at half the speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Append the last target sent to the Position table as the next P[n], with the speeds of the current tab</source>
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
    <message>
        <source>What the robot reports about itself: coils 0–2 and the status bits of input register 18</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot outputs RO[1..8] (coils 0 and 3–9); RO[1] switches the effector (gripper or vacuum). A program sets them with RO[n]=ON/OFF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital outputs DO[1..16] (coils 16–31). A program sets them with DO[n]=ON/OFF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Digital inputs DI[1..16] (discrete inputs 0–15), read only. On the virtual robot DI[n] is wired back from DO[n] by default (a loopback plug)</source>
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
    <message>
        <source>How much of the recording the plots show [s]; the last 60 s are kept whatever is shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget every recorded sample and start the plots again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The latest sample: target and actual joint angles θ1 / θ2 / θ3 [°] and joint speeds ω1 / ω2 / ω3 [°/s]</source>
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
    <name>RobotChoice</name>
    <message>
        <source>the embedded virtual robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the external robot at %1:%2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RobotStatusPanel</name>
    <message>
        <source>Joint speeds (input 6–11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ω</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The joint speed the robot reports, in degrees and radians per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>–</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local control (coil 12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive the robot from this panel: while it is on, the robot refuses every move from Modbus (jogs, points, programs) with exception 02; HOLD still works</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the robot to these joint angles (the local target, holding 14–19); only under local control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send position</source>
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
    <message>
        <source>Apply to the embedded robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sets these now. The connection faults (drop, delay, exceptions) are fixed when the robot starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faults are read-only over Modbus, so that a pendant cannot switch an exercise off. Set them when the robot starts: deltasim --drop-after N --delay-ms MS --exception-rate F --exception-code C --stall-motor K --encoder-noise DEG --stuck-sensor on|off, or the &quot;faults&quot; section of deltasim --config FILE.json (docs/register-map.md).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each arm has its own upper arm (LA) and forearm (LB); a forearm&apos;s is split between its knee and its wrist. Gravity pulls on them when it is enabled (Status).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The DC motor and gearbox of joint 1. Each joint has its own: make one weaker and watch its joint lag in Monitor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The DC motor and gearbox of joint 2. Each joint has its own: make one weaker and watch its joint lag in Monitor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The DC motor and gearbox of joint 3. Each joint has its own: make one weaker and watch its joint lag in Monitor.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::CellPanel</name>
    <message>
        <source>default (one part)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene reset: every part is back where the scene has it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene not reset: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot is in the new scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This robot has no work cell (map version 3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene %1 is used when the embedded robot starts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The work cell the embedded robot stands in; choosing one starts it afresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An external robot&apos;s scene is its own (deltasim --scene)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The belt&apos;s values are used when the embedded robot starts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This scene has no belt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>while DO[%1] is on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>of running, %1 parts in all; photo-eye on DI[%2]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::ClassroomTile</name>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select this robot for Inject and Clear faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click to watch this robot in a read-only pendant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unreachable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAULT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>last motion %1 ago</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>placed %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dropped %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missed %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hit %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::ClassroomWindow</name>
    <message>
        <source>Open a roster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rosters (*.csv *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2, observer port %3, instructor port %4. Click to watch it in a read-only pendant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Watching %1 in a read-only pendant (%2:%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot start a pendant to watch %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 robots, each polled every %3 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: sent to %2 robots…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HOLD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: done on %2 robots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: done on %2, failed on %3 (%4)</source>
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
        <source>the port must be 1…65535</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an IP address (for example 192.0.2.10 or ::1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the embedded virtual robot on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, at %1.</source>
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
    <message>
        <source>Not sent: the link went down before the robot acknowledged the target (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α1 — α2 — α3 — (no solution)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Staged, not sent: press Move (or Enter) to send it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sending the target: waiting for the robot to acknowledge it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target sent: the robot acknowledged it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot refused the target: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not read back: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V%1 [°/s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V%1 [°/s], not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed limit of motor %1 for this move [°/s]; 0 = the robot&apos;s default. Sent with the target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This robot has only the original register block, which has no speed registers: it moves at its own speed and this value is not sent (Save as P[n] still stores it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: jogging is off until it ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the red field was not sent (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the staged x, y, z were not sent (Move sends them)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the last target sent as %1 (row %2 of Position): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped by a collision (reading what it hit…)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped by a collision: %1. The next target that does not go deeper moves the robot again</source>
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
    <message>
        <source>HOLD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HOLD (Esc): stop the robot where it is, and the replay or program that moves it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>■ held</source>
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
    <name>deltalab::app::PointTableModel</name>
    <message>
        <source>%1: a point&apos;s name is one line of text, not empty; it keeps its name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2: &quot;%3&quot; is not a number; the cell keeps %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2: a speed is not negative; the cell keeps %3.</source>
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
    <message numerus="yes">
        <source>; skipped %n empty row(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The last session&apos;s point file %1 is no longer there: the table is empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not reopen the last session&apos;s point file: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reopened the last session&apos;s point file: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> in the original tool&apos;s format (labels become P[1], P[2], …)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: %1</source>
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
    <message>
        <source>note: </source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source> · %n note(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>deltalab::app::RobotSession</name>
    <message>
        <source>Embedded robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HOLD not sent: not connected to a robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HOLD: the robot stops where it is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HOLD: this robot has no HOLD coil; its pose was sent as the target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected to a robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected to a robot (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>deltalab::app::RobotStatusPanel</name>
    <message>
        <source>Under local control: the robot moves only with Send position; moves from the pendant are refused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local control off: the robot takes moves from Modbus again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local control not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sent: the robot moves to θ = %1°, %2°, %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refused: the robot cannot go there (outside its joint limits or out of reach, exception 03)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refused: the robot is not under local control (exception 02)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not sent: the robot is not under local control (tick Local control first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot is under local control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Local control off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °/s (%2 rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This robot has no local control (map version 4: the embedded robot and deltasim have it)</source>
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
    <message>
        <source>collision</source>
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
    <message>
        <source>Show:</source>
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
        <source>on</source>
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
        <source>short answer</source>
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
    <message>
        <source>Unavailable: this robot has no virtual-robot parameters at holding %1–%2 (%3). The panel works with the embedded robot and any deltasim.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unavailable: the motor constants read as zero, so registers 100… of this robot are not a DeltaLab parameter block.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Connecting to %1, the robot of the last session (Communication to change it)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
