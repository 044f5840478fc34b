#!/usr/bin/python3
"""The far side of the Bluetooth tests: drives a python-dbusmock `bluez5` mock on a private bus.

The C++ test starts dbus-daemon and `python3 -m dbusmock --system --template bluez5`, then this
script, and talks to it over stdin/stdout, one line per command:

  adapter NAME                     AddAdapter (e.g. hci0)
  power on|off                     the adapter's Powered property
  device ADDR NAME [UUID ...]      AddDevice, with the service UUIDs it advertises
  service ADDR SVC CHAR:FLAGS ...  a GATT service with characteristics (flags: read,write,notify,
                                   nostartnotify); notify characteristics get a CCCD (0x2902)
  notify ADDR CHAR HEX             push a characteristic Value (a notification; also what
                                   ReadValue answers)
  drop ADDR                        the device goes away: Connected/ServicesResolved false
  shimmer ADDR                     answer RFCOMM (SPP) connections to ADDR as a Shimmer3 would
  spp-mute ADDR                    accept RFCOMM connections to ADDR but never answer
  spp-text ADDR HEX                a serial bridge: repeat the text line HEX every 10 ms
  shimmer-drop ADDR                close the current RFCOMM connection mid-stream
  quit

Each command answers "ok ..." or "error ...". Asynchronous "event ..." lines report what Qt did
(connect, start-notify, cccd-write, char-write, rfcomm-connected, shimmer-rx HEX, streaming, stopped).

What BlueZ itself would do and the template does not: after Device1.Connect the mock must set
Connected and ServicesResolved (Qt waits for ServicesResolved), and for SPP the test plays
bluetoothd's part of ProfileManager1: when Qt calls Device1.ConnectProfile, a UNIX socketpair is
made and one end handed to Qt's registered profile object through Profile1.NewConnection.
"""

import os
import socket
import sys

import dbus
import dbus.mainloop.glib
from gi.repository import GLib

sys.dont_write_bytecode = True  # no __pycache__ in the source tree for the import below
from bluez_mock_shimmer import ShimmerLink, out  # noqa: E402

MOCK = 'org.freedesktop.DBus.Mock'
BLUEZ = 'org.bluez'
CCCD = '00002902-0000-1000-8000-00805f9b34fb'

def device_path(adapter, addr):
    return f'/org/bluez/{adapter}/dev_' + addr.upper().replace(':', '_')


class Peer:
    def __init__(self, client_pid):
        self.bus = dbus.SystemBus()
        self.client_pid = client_pid
        self.adapter = 'hci0'
        self.chars = {}        # (addr, uuid) -> characteristic path
        self.profiles = {}     # uuid -> profile object path Qt registered
        self.shimmer = set()   # addresses answering SPP
        self.mute = set()      # addresses that accept SPP connections but never answer
        self.text = {}         # address -> the text line an SPP serial bridge repeats
        self.links = {}        # addr -> ShimmerLink
        self.gatt_devices = set()
        self.handle = 0x10
        self.pending = b''
        self.bus.add_signal_receiver(self.on_method_called, signal_name='MethodCalled',
                                     dbus_interface=MOCK, path_keyword='path')

    def mock(self, path):
        return dbus.Interface(self.bus.get_object(BLUEZ, path, introspect=False), MOCK)

    def bluez_mock(self):
        return dbus.Interface(self.bus.get_object(BLUEZ, '/', introspect=False), 'org.bluez.Mock')

    def add_object(self, path, iface, props, methods):
        self.mock('/').AddObject(path, iface, dbus.Dictionary(props, signature='sv'),
                                 dbus.Array(methods, signature='(ssss)'))

    def update(self, path, iface, props):
        self.mock(path).UpdateProperties(iface, props)

    # --- Qt's calls to the mock, seen through dbusmock's MethodCalled signal ---
    def on_method_called(self, name, args, path=None):
        if name == 'RegisterProfile':
            self.profiles[str(args[1]).lower()] = str(args[0])
        elif name == 'Connect' and path:
            addr = self.addr_of(path)
            out(f'event connect {addr}')
            if addr in self.gatt_devices:
                GLib.idle_add(self.resolve, path)
        elif name == 'Disconnect' and path:
            out(f'event disconnect {self.addr_of(path)}')
            GLib.idle_add(self.unresolve, path)
        elif name == 'StartNotify':
            self.update(path, 'org.bluez.GattCharacteristic1', {'Notifying': True})
            out(f'event start-notify {self.uuid_of(path)}')
        elif name == 'WriteValue' and path and '/desc' in path:
            out('event cccd-write ' + bytes(args[0]).hex())
        elif name == 'WriteValue' and path:
            out(f'event char-write {self.uuid_of(path)} ' + bytes(args[0]).hex())
        elif name == 'ConnectProfile' and path:
            addr = self.addr_of(path)
            if addr in self.shimmer or addr in self.mute or addr in self.text:
                GLib.idle_add(self.new_connection, addr, path, str(args[0]).lower())

    def addr_of(self, path):
        return path.split('/dev_')[-1].split('/')[0].replace('_', ':')

    def uuid_of(self, path):
        for (_, uuid), p in self.chars.items():
            if p == path:
                return uuid
        return '?'

    def resolve(self, path):
        self.update(path, 'org.bluez.Device1', {'Connected': True, 'ServicesResolved': True})
        return False

    def unresolve(self, path):
        self.update(path, 'org.bluez.Device1', {'Connected': False, 'ServicesResolved': False})
        return False

    def client_name(self):
        daemon = dbus.Interface(self.bus.get_object('org.freedesktop.DBus', '/org/freedesktop/DBus'),
                                'org.freedesktop.DBus')
        own = self.bus.get_unique_name()
        for name in daemon.ListNames():
            if not name.startswith(':') or name == own:
                continue
            try:
                if int(daemon.GetConnectionUnixProcessID(name)) == self.client_pid:
                    return name
            except dbus.DBusException:
                continue
        return None

    def new_connection(self, addr, dev_path, uuid):
        profile = self.profiles.get(uuid)
        client = self.client_name()
        if not profile or not client:
            out(f'event rfcomm-failed no profile or client for {uuid}')
            return False
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        fd = dbus.types.UnixFd(theirs.fileno())
        theirs.close()
        old = self.links.pop(addr, None)
        if old:
            old.close()
        self.links[addr] = ShimmerLink(ours, mute=addr in self.mute, text=self.text.get(addr))
        obj = self.bus.get_object(client, profile, introspect=False)
        dbus.Interface(obj, 'org.bluez.Profile1').NewConnection(
            dbus.ObjectPath(dev_path), fd, dbus.Dictionary({}, signature='sv'),
            reply_handler=lambda: out(f'event rfcomm-connected {addr}'),
            error_handler=lambda e: out(f'event rfcomm-failed {e}'))
        return False

    # --- commands from the test ---
    def cmd_adapter(self, name):
        self.adapter = name
        return self.bluez_mock().AddAdapter(name, 'lodestone-test')

    def cmd_power(self, state):
        self.update(f'/org/bluez/{self.adapter}', 'org.bluez.Adapter1', {'Powered': state == 'on'})
        return state

    def cmd_device(self, addr, name, *uuids):
        path = self.bluez_mock().AddDevice(self.adapter, addr, name)
        if uuids:
            self.update(path, 'org.bluez.Device1',
                        {'UUIDs': dbus.Array([u.lower() for u in uuids], signature='s')})
        return path

    def cmd_service(self, addr, svc_uuid, *chars):
        dev = device_path(self.adapter, addr)
        svc = f'{dev}/service{self.handle:04x}'
        self.handle += 1
        self.add_object(svc, 'org.bluez.GattService1', {
            'UUID': dbus.String(svc_uuid.lower()), 'Primary': dbus.Boolean(True),
            'Device': dbus.ObjectPath(dev), 'Includes': dbus.Array([], signature='o')}, [])
        for spec in chars:
            uuid, flags = spec.split(':')
            flags = flags.split(',')
            # "nostartnotify": a characteristic without StartNotify, so Qt's CCCD write fails
            # (DescriptorWriteError) while Value changes still arrive, as seen with some stacks.
            methods = [('ReadValue', 'a{sv}', 'ay', 'ret = self.props["org.bluez.GattCharacteristic1"]["Value"]'),
                       ('WriteValue', 'aya{sv}', '', '')]
            if 'nostartnotify' in flags:
                flags.remove('nostartnotify')
                methods += [('StartNotify', '', '', 'raise dbus.exceptions.DBusException('
                             '"StartNotify refused by the test", name="org.bluez.Error.NotSupported")')]
            else:
                methods += [('StartNotify', '', '', ''), ('StopNotify', '', '', '')]
            ch = f'{svc}/char{self.handle:04x}'
            self.handle += 1
            self.add_object(ch, 'org.bluez.GattCharacteristic1', {
                'UUID': dbus.String(uuid.lower()), 'Service': dbus.ObjectPath(svc),
                'Value': dbus.Array([], signature='y'), 'Notifying': dbus.Boolean(False),
                'Flags': dbus.Array(flags, signature='s')}, methods)
            self.chars[(addr.upper(), uuid.lower())] = ch
            if 'notify' in flags:
                desc = f'{ch}/desc{self.handle:04x}'
                self.handle += 1
                self.add_object(desc, 'org.bluez.GattDescriptor1', {
                    'UUID': dbus.String(CCCD), 'Characteristic': dbus.ObjectPath(ch),
                    'Value': dbus.Array([0, 0], signature='y'),
                    'Flags': dbus.Array(['read', 'write'], signature='s')}, [
                        ('ReadValue', 'a{sv}', 'ay', 'ret = dbus.Array([0, 0], signature="y")'),
                        ('WriteValue', 'aya{sv}', '', '')])
        self.gatt_devices.add(addr.upper())
        return svc

    def cmd_notify(self, addr, uuid, hexdata):
        path = self.chars[(addr.upper(), uuid.lower())]
        self.update(path, 'org.bluez.GattCharacteristic1',
                    {'Value': dbus.Array(bytes.fromhex(hexdata), signature='y')})
        return str(len(hexdata) // 2)

    def cmd_drop(self, addr):
        # Through the template's Disconnect, which also clears its own "connected" flag (else the
        # next Connect fails with AlreadyConnected).
        path = device_path(self.adapter, addr)
        dbus.Interface(self.bus.get_object(BLUEZ, path, introspect=False), 'org.bluez.Device1').Disconnect()
        self.update(path, 'org.bluez.Device1', {'Connected': False, 'ServicesResolved': False})
        return addr

    def cmd_shimmer(self, addr):
        self.shimmer.add(addr.upper())
        return addr

    def cmd_spp_text(self, addr, hexline):
        self.text[addr.upper()] = bytes.fromhex(hexline)
        return addr

    def cmd_spp_mute(self, addr):
        self.mute.add(addr.upper())
        return addr

    def cmd_shimmer_drop(self, addr):
        link = self.links.pop(addr.upper(), None)
        if not link:
            raise RuntimeError('no RFCOMM connection to ' + addr)
        link.close()
        return addr

    def on_stdin(self, fd, _cond):
        data = os.read(fd, 4096)
        if not data:
            loop.quit()
            return False
        self.pending += data
        while b'\n' in self.pending:
            line, self.pending = self.pending.split(b'\n', 1)
            if not self.run(line.decode().split()):
                loop.quit()
                return False
        return True

    def run(self, words):
        if not words:
            return True
        if words[0] == 'quit':
            out('ok quit')
            return False
        handler = getattr(self, 'cmd_' + words[0].replace('-', '_'), None)
        if handler is None:
            out('error unknown command ' + words[0])
            return True
        try:
            out(f'ok {handler(*words[1:])}')
        except Exception as e:  # reported to the test, which fails with the message
            out(f'error {words[0]}: {e}')
        return True


def wait_for_bluez(bus, seconds):
    daemon = dbus.Interface(bus.get_object('org.freedesktop.DBus', '/org/freedesktop/DBus'),
                            'org.freedesktop.DBus')
    deadline = GLib.get_monotonic_time() + seconds * 1_000_000
    while GLib.get_monotonic_time() < deadline:
        if daemon.NameHasOwner(BLUEZ):
            return True
        GLib.usleep(20_000)
    return False


if __name__ == '__main__':
    if len(sys.argv) != 2:
        sys.exit('usage: bluez_mock_peer.py CLIENT_PID  (DBUS_SYSTEM_BUS_ADDRESS must be private)')
    dbus.mainloop.glib.DBusGMainLoop(set_as_default=True)
    peer = Peer(int(sys.argv[1]))
    if not wait_for_bluez(peer.bus, 10):
        out('error org.bluez did not appear on the bus')
        sys.exit(1)
    loop = GLib.MainLoop()
    GLib.io_add_watch(sys.stdin.fileno(), GLib.IO_IN | GLib.IO_HUP, peer.on_stdin)
    out('ready')
    loop.run()
    for link in list(peer.links.values()):
        link.close()
