#!/usr/bin/python3
"""An independent Modbus TCP client (pymodbus 3.0) against deltasim, for tests/sim.

usage: pymodbus_peer.py HOST PORT
Prints one "name value" line per check; the C++ test asserts the values.
"""
import struct
import sys
import threading

from pymodbus.client import ModbusTcpClient

from peer_words import floats_abcd, code

host, port = sys.argv[1], int(sys.argv[2])
UNIT = 1
MAP_VERSION = 4  # input register 21 (docs/register-map.md)


client = ModbusTcpClient(host, port=port, timeout=3)
if not client.connect():
    print("connect failed")
    sys.exit(1)

# FC07 (read exception status) is not in the map: illegal function.
print("bad_function", code(client.read_exception_status(slave=UNIT)))
# Holding 50 lies in the gap between the move block and the parameters: illegal address.
print("bad_address", code(client.read_holding_registers(50, 2, slave=UNIT)))
# A NaN target is refused whole: illegal data value, reason 1 in input register 19.
print("nan_target", code(client.write_registers(0, floats_abcd(10.0, float("nan"), 20.0), slave=UNIT)))
print("reason", client.read_input_registers(19, 1, slave=UNIT).registers[0])
# A good target is accepted; its registers read back as written.
print("good_target", code(client.write_registers(0, floats_abcd(10.0, 15.0, 20.0), slave=UNIT)))
back = client.read_holding_registers(0, 6, slave=UNIT).registers
print("target_back", " ".join("%.3f" % struct.unpack(">f", struct.pack(">HH", back[i], back[i + 1]))[0]
                              for i in range(0, 6, 2)))
# Writing the read-only "reached" coil: illegal address.
print("readonly_coil", code(client.write_coil(1, True, slave=UNIT)))
# Local control (coil 12): a target is refused (illegal address, reason 8, status bit 7), the
# local target (holding 14–19) is taken and holding 0–5 show it; off again, a target is taken.
print("local_on", code(client.write_coil(12, True, slave=UNIT)))
print("local_target_refused", code(client.write_registers(0, floats_abcd(1.0, 2.0, 3.0), slave=UNIT)))
inputs = client.read_input_registers(18, 2, slave=UNIT).registers
print("local_status", "%d %d" % ((inputs[0] >> 7) & 1, inputs[1]))
print("local_send", code(client.write_registers(14, floats_abcd(12.0, 16.0, 22.0), slave=UNIT)))
back = client.read_holding_registers(0, 6, slave=UNIT).registers
print("local_back", " ".join("%.3f" % struct.unpack(">f", struct.pack(">HH", back[i], back[i + 1]))[0]
                             for i in range(0, 6, 2)))
print("local_off", code(client.write_coil(12, False, slave=UNIT)))
print("local_off_target", code(client.write_registers(0, floats_abcd(10.0, 15.0, 20.0), slave=UNIT)))
client.close()

# Many clients at once, each with its own connection.
CLIENTS, READS = 10, 20
ok = []
lock = threading.Lock()


def worker():
    c = ModbusTcpClient(host, port=port, timeout=3)
    good = 0
    if c.connect():
        for _ in range(READS):
            rr = c.read_input_registers(0, 22, slave=UNIT)
            if not rr.isError() and len(rr.registers) == 22 and rr.registers[21] == MAP_VERSION:
                good += 1
        c.close()
    with lock:
        ok.append(good)


threads = [threading.Thread(target=worker) for _ in range(CLIENTS)]
for t in threads:
    t.start()
for t in threads:
    t.join(20)
print("many_clients", len(ok), sum(ok))
