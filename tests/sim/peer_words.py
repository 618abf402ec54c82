"""What the pymodbus peers of tests/sim share: the map's ABCD floats and a reply's exception."""
import struct
import sys


def floats_abcd(*values):
    """The registers of `values` as floats, high word first (ABCD)."""
    regs = []
    for v in values:
        hi, lo = struct.unpack(">HH", struct.pack(">f", v))
        regs += [hi, lo]
    return regs


def floats(regs):
    """ABCD float registers as "%.3f" values separated by spaces."""
    return " ".join("%.3f" % struct.unpack(">f", struct.pack(">HH", regs[i], regs[i + 1]))[0]
                    for i in range(0, len(regs), 2))


def code(response):
    """The exception code of a reply, 0 for a normal one."""
    return response.exception_code if response.isError() else 0


def connect(host, *ports):
    """One connected client per port; prints "connect failed" and exits 1 when one fails."""
    from pymodbus.client import ModbusTcpClient
    clients = [ModbusTcpClient(host, port=p, timeout=3) for p in ports]
    if not all(c.connect() for c in clients):
        print("connect failed")
        sys.exit(1)
    return clients
