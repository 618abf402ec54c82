#!/usr/bin/python3
"""A Modbus TCP robot written with pymodbus (not DeltaLab code): the independent peer for the
link tests. It holds the DeltaLab register map (or, with --original, only the original lab
robot's block: holding 0-5 and coils 0-2), logs every holding-register write to --log, and
"reaches" every target at once (coil 1, status bit, completed sequence). --hold A1,A2,A3 starts
it holding that target in holding 0-5 (floats, high word first); --no-map-version leaves input
register 21 at 0, as a generic server answering zeros for everything would. --nan-feedback
reports NaN as the actual angle of joint 1; --swap-stored-words stores each target float with
its two words swapped (it reads back other than written).

Prints "peer listening on 127.0.0.1:PORT" once it accepts connections; exits after --lifetime
seconds so a crashed test never leaves it behind. Binds 127.0.0.1 only.
"""
import argparse
import asyncio
import logging
import os
import struct

from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext
from pymodbus.server.async_io import ModbusTcpServer

INPUT_STATUS, INPUT_COMPLETED, INPUT_VERSION = 18, 20, 21
STATUS_REACHED = 1 << 1


class RobotContext(ModbusSlaveContext):
    def __init__(self, args):
        self.args = args
        holding = 6 if args.original else 200
        coils = 3 if args.original else 32
        super().__init__(
            hr=ModbusSequentialDataBlock(0, [0] * holding),
            co=ModbusSequentialDataBlock(0, [0] * coils),
            ir=ModbusSequentialDataBlock(0, [0] * 22),
            di=ModbusSequentialDataBlock(0, [0] * 16),
            zero_mode=True,
        )
        if not args.original and not args.no_map_version:
            self.store["i"].setValues(INPUT_VERSION, [1])
        if args.nan_feedback:
            self.store["i"].setValues(0, [0x7FC0, 0x0000])  # θ1 actual = NaN
        if args.hold:
            words = []
            for angle in args.hold.split(","):
                high, low = struct.unpack(">HH", struct.pack(">f", float(angle)))
                words += [high, low]
            self.store["h"].setValues(0, words)

    def validate(self, fc_as_hex, address, count=1):
        if self.args.original and fc_as_hex in (2, 4):
            return False  # no discrete inputs, no input registers: exception 02
        if self.args.refuse_targets and fc_as_hex in (6, 16) and address < 6:
            return False  # every target refused with exception 02
        return super().validate(fc_as_hex, address, count)

    def setValues(self, fc_as_hex, address, values):
        if fc_as_hex == 16 and address == 0:
            self.target_writes = getattr(self, "target_writes", 0) + 1
            if self.target_writes == self.args.crash_on_target:
                os._exit(3)  # killed on receipt: nothing applied, logged or answered
        stored = list(values)
        if self.args.swap_stored_words and fc_as_hex == 16 and address == 0:
            for i in range(0, min(6, len(stored)) - 1, 2):
                stored[i], stored[i + 1] = stored[i + 1], stored[i]
        super().setValues(fc_as_hex, address, stored)
        if fc_as_hex in (6, 16):
            with open(self.args.log, "a", encoding="ascii") as log:
                log.write(f"hr {address} " + " ".join(str(v) for v in values) + "\n")
            if address == 0 and len(values) >= 6:
                self.store["c"].setValues(1, [1])  # reached at once
                if not (self.args.original or self.args.no_map_version) and len(values) >= 13:
                    self.store["i"].setValues(INPUT_COMPLETED, [values[12]])
                    self.store["i"].setValues(INPUT_STATUS, [STATUS_REACHED])
        elif fc_as_hex in (5, 15):
            with open(self.args.log, "a", encoding="ascii") as log:
                log.write(f"co {address} " + " ".join(str(int(v)) for v in values) + "\n")


async def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--port", type=int, default=0)
    parser.add_argument("--log", required=True)
    parser.add_argument("--original", action="store_true")
    parser.add_argument("--refuse-targets", action="store_true")
    parser.add_argument("--hold", default="", help="A1,A2,A3: the target held at start [deg]")
    parser.add_argument("--no-map-version", action="store_true")
    parser.add_argument("--nan-feedback", action="store_true")
    parser.add_argument("--swap-stored-words", action="store_true")
    parser.add_argument("--lifetime", type=float, default=60.0)
    parser.add_argument("--crash-on-target", type=int, default=0,
                        help="exit abruptly on receiving the Nth target write (1-based)")
    args = parser.parse_args()
    logging.basicConfig(level=logging.CRITICAL)
    context = ModbusServerContext(slaves={1: RobotContext(args)}, single=False)
    server = ModbusTcpServer(context, address=("127.0.0.1", args.port), allow_reuse_address=True)
    task = asyncio.create_task(server.serve_forever())
    await server.serving
    port = server.server.sockets[0].getsockname()[1]
    print(f"peer listening on 127.0.0.1:{port}", flush=True)
    try:
        await asyncio.wait_for(task, timeout=args.lifetime)
    except asyncio.TimeoutError:
        pass


if __name__ == "__main__":
    asyncio.run(main())
