#!/usr/bin/python3
"""An independent Modbus TCP client (pymodbus 3.0) against deltasim's read-only observer port.

usage: pymodbus_observer_peer.py HOST PORT OBSERVER_PORT
Moves the robot through PORT, watches it through OBSERVER_PORT, tries every write function
code there, and prints one "name value" line per check; the C++ test asserts the values.
"""
import sys

from peer_words import code, connect, floats, floats_abcd

host, port, observer_port = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
UNIT = 1


def snapshot(c):
    """Everything a write could change, and the feedback, as one comparable tuple."""
    return (tuple(c.read_holding_registers(0, 14, slave=UNIT).registers),
            tuple(c.read_holding_registers(100, 18, slave=UNIT).registers),
            tuple(c.read_coils(0, 32, slave=UNIT).bits[:32]),
            tuple(c.read_input_registers(0, 21, slave=UNIT).registers))


main, watcher = connect(host, port, observer_port)

# The student moves the robot; the instructor sees the new target and the reached pose.
print("move", code(main.write_registers(0, floats_abcd(25.0, -10.0, 35.0), slave=UNIT)))
print("observer_target", floats(watcher.read_holding_registers(0, 6, slave=UNIT).registers))
print("observer_angles", floats(watcher.read_input_registers(0, 6, slave=UNIT).registers))
print("observer_reached", int(watcher.read_coils(1, 1, slave=UNIT).bits[0]))
print("same_view", int(snapshot(main) == snapshot(watcher)))
print("same_inputs", int(main.read_discrete_inputs(0, 16, slave=UNIT).bits[:16]
                         == watcher.read_discrete_inputs(0, 16, slave=UNIT).bits[:16]))

# Every write function code is refused with 01 and changes nothing.
before = snapshot(main)
print("fc05", code(watcher.write_coil(16, True, slave=UNIT)))
print("fc06", code(watcher.write_register(13, 50, slave=UNIT)))
print("fc15", code(watcher.write_coils(16, [True] * 8, slave=UNIT)))
print("fc16", code(watcher.write_registers(0, floats_abcd(10.0, 20.0, 30.0), slave=UNIT)))
print("fc23", code(watcher.readwrite_registers(read_address=0, read_count=6, write_address=0,
                                               write_registers=floats_abcd(10.0, 20.0, 30.0),
                                               slave=UNIT)))
print("unchanged", int(snapshot(main) == before))
print("target_after", floats(main.read_holding_registers(0, 6, slave=UNIT).registers))
main.close()
watcher.close()
