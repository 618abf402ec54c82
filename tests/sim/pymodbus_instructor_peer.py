#!/usr/bin/python3
"""An independent Modbus TCP client (pymodbus 3.0) against deltasim's instructor port.

usage: pymodbus_instructor_peer.py HOST PORT INSTRUCTOR_PORT
Moves the robot through PORT, then through INSTRUCTOR_PORT tries the student's commands (a
move, the effector) and the instructor's (a stalled motor, HOLD), and prints one "name value"
line per check; the C++ test asserts the values.
"""
import sys

from peer_words import code, connect, floats, floats_abcd

host, port, instructor_port = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
UNIT = 1
STALLED_MOTOR = 194
HOLD = 10


student, instructor = connect(host, port, instructor_port)

print("student_move", code(student.write_registers(0, floats_abcd(25.0, -10.0, 35.0), slave=UNIT)))
print("instructor_move",
      code(instructor.write_registers(0, floats_abcd(10.0, 20.0, 30.0), slave=UNIT)))
print("instructor_effector", code(instructor.write_coil(0, True, slave=UNIT)))
print("target_after", floats(student.read_holding_registers(0, 6, slave=UNIT).registers))
print("instructor_stall", code(instructor.write_register(STALLED_MOTOR, 3, slave=UNIT)))
print("stall_seen", student.read_holding_registers(STALLED_MOTOR, 1, slave=UNIT).registers[0])
print("student_stall", code(student.write_register(STALLED_MOTOR, 0, slave=UNIT)))
print("instructor_hold", code(instructor.write_coil(HOLD, True, slave=UNIT)))
print("hold_seen", int(student.read_coils(HOLD, 1, slave=UNIT).bits[0]))
student.close()
instructor.close()
