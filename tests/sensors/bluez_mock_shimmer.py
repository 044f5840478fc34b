"""The emulated Shimmer3 (BtStream firmware) behind one RFCOMM connection of bluez_mock_peer.py.

Answers the commands a host sends (inquiry, set sensors, set sampling rate, calibration read-out,
start and stop streaming) as BtStream does, and streams data packets every 10 ms while started.
Used as an SPP serial bridge repeating a text line, or a device that never answers, too.
"""

import struct
import sys

from gi.repository import GLib

# The emulated Shimmer3 (BtStream): LSM303DLHC magnetometer channels listed X, Z, Y as the firmware
# does, the data big-endian; an analog accelerometer (3 x u16 LE) until the host sets the sensors.
CH_ACCEL = [0x00, 0x01, 0x02]
CH_MAG = [0x07, 0x09, 0x08]
# Raw counts sent in every packet, and the stored calibration (offset, sensitivity) the 0x2D
# read-out reports: (raw - offset) / sensitivity * 100 = (50, -20, 40) uT.
MAG_RAW = {0x07: 560, 0x08: -240, 0x09: 422}
MAG_OFFSET = (10, -20, 30)
MAG_SENS = (1100, 1100, 980)


def out(line):
    sys.stdout.write(line + '\n')
    sys.stdout.flush()


def calibration_block(offset, sens, align):
    return struct.pack('>3h3h', *offset, *sens) + bytes((a & 0xFF) for a in align)


class ShimmerLink:
    """One RFCOMM connection: answers BtStream commands and streams data packets."""

    def __init__(self, sock, mute=False, text=None):
        self.mute = mute or text is not None
        self.text = text
        self.sock = sock
        self.sock.setblocking(False)
        self.rx = b''
        self.channels = CH_ACCEL + CH_MAG
        self.divisor = 640
        self.ticks = 0
        self.timer = None
        self.sent = 0
        self.watch = GLib.io_add_watch(sock.fileno(), GLib.IO_IN | GLib.IO_HUP | GLib.IO_ERR, self.on_io)
        if text is not None:  # an SPP serial bridge: text lines from the start, commands ignored
            self.timer = GLib.timeout_add(10, self.tick)

    def send(self, data):
        try:
            self.sock.sendall(data)
        except OSError:
            pass

    def on_io(self, _fd, cond):
        try:
            data = self.sock.recv(4096)
        except BlockingIOError:
            return True
        except OSError:
            data = b''
        if not data:
            out('event rfcomm-closed')
            self.close()
            return False
        out('event shimmer-rx ' + data.hex())
        if not self.mute:
            self.rx += data
            self.process()
        return True

    def process(self):
        while self.rx:
            cmd = self.rx[0]
            need = {0x08: 4, 0x05: 3}.get(cmd, 1)
            if len(self.rx) < need:
                return
            args, self.rx = self.rx[1:need], self.rx[need:]
            if cmd == 0x01:  # inquiry
                nchan = len(self.channels)
                self.send(b'\xff' + bytes([0x02]) + struct.pack('<H', self.divisor) + bytes([0, 0, 0x20, 0])
                          + bytes([nchan, 1]) + bytes(self.channels))
            elif cmd == 0x08:  # set sensors
                mask = args[0] | args[1] << 8 | args[2] << 16
                self.channels = (CH_ACCEL if mask & 0x80 else []) + (CH_MAG if mask & 0x20 else [])
                self.send(b'\xff')
            elif cmd == 0x05:  # set sampling rate
                self.divisor = struct.unpack('<H', args)[0]
                self.send(b'\xff')
            elif cmd == 0x2C:  # all calibration
                identity = [100, 0, 0, 0, 100, 0, 0, 0, 100]
                blank = b'\xff' * 21
                cal = blank + blank + calibration_block(MAG_OFFSET, MAG_SENS, identity) + blank
                self.send(b'\xff\x2d' + cal)
            elif cmd == 0x07:  # start streaming
                self.send(b'\xff')
                if self.timer is None:
                    self.timer = GLib.timeout_add(10, self.tick)
                out('event streaming')
            elif cmd == 0x20:  # stop streaming
                if self.timer is not None:
                    GLib.source_remove(self.timer)
                    self.timer = None
                self.send(b'\xff')
                out(f'event stopped {self.sent}')
            else:
                out(f'event shimmer-unknown {cmd:02x}')

    def tick(self):
        if self.text is not None:
            self.send(self.text)
            self.sent += 1
            return True
        self.ticks = (self.ticks + self.divisor) & 0xFFFF
        packet = b'\x00' + struct.pack('<H', self.ticks)
        for ch in self.channels:
            if ch in MAG_RAW:
                packet += struct.pack('>h', MAG_RAW[ch])
            else:
                packet += struct.pack('<H', 2048)
        self.send(packet)
        self.sent += 1
        return True

    def close(self):
        if self.timer is not None:
            GLib.source_remove(self.timer)
            self.timer = None
        if self.watch is not None:
            GLib.source_remove(self.watch)
            self.watch = None
        try:
            self.sock.close()
        except OSError:
            pass
