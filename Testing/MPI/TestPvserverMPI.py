"""A client-server session: `mpiexec -n P pvserver` on a free port of this machine, this pvpython
connected to it, the plugin loaded on the server's ranks, and the session checks of
lbo_mpi_session.py (a sphere cloud spread by LaplaceBeltramiDistribute, Normals, Area Elements,
Eigenvectors, Reconstruction, Spectral Filter and Signatures, fetched to the client and compared
with the serial run and the sphere's spectrum).

The server runs in a process group of its own, which is ended at the end in any case (also on a
failure, an exception, or when the watchdog fires after WATCHDOG seconds, before ctest's timeout).

Usage: pvpython TestPvserverMPI.py <mpiexec> <ranks> <pvserver> <plugin.so> <work dir>
       [mpiexec options...]
"""
import os
import signal
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paraview.simple as simple  # noqa: E402

import lbo_mpi_session  # noqa: E402

WATCHDOG = 240  # seconds; the ctest timeout is 300
mpiexec, ranks, pvserver, plugin, work = sys.argv[1:6]
ranks = int(ranks)
options = sys.argv[6:]


def free_port():
    """A TCP port nobody listens on now (the kernel's choice for a bind to port 0)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def stop(server):
    """Ends the server's process group: SIGTERM, then SIGKILL after 10 s."""
    if server.poll() is not None:
        return
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(server.pid, sig)
        except ProcessLookupError:
            return
        try:
            server.wait(10)
            return
        except subprocess.TimeoutExpired:
            pass


def start():
    """Starts the server on a free port; returns (process, port). Its output goes to a log file
    in `work` (through mpiexec it comes block-buffered, so it cannot tell when the server
    listens: the client's connection attempts do)."""
    port = free_port()
    os.makedirs(work, exist_ok=True)
    command = [mpiexec] + options + ["-n", str(ranks), pvserver, "--server-port=%d" % port, "--timeout=4"]
    print("starting:", " ".join(command), flush=True)
    # pvpython initialised MPI as a singleton, which leaves its launcher's variables in this
    # environment; an mpiexec that inherits them ends at once. Only the run-as-root permission
    # is kept.
    environment = {k: v for k, v in os.environ.items()
                   if not k.startswith(("OMPI_", "PMIX_", "ORTE_", "OPAL_")) or k.startswith("OMPI_ALLOW_RUN_AS_ROOT")}
    log = open(os.path.join(work, "pvserver_%d.log" % port), "w")
    server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=environment,
                              start_new_session=True)
    return server, port


status = 1
server = None
watchdog = threading.Timer(WATCHDOG, lambda: (print("FAILED: watchdog", flush=True),
                                              server is not None and stop(server), os._exit(1)))
watchdog.daemon = True
watchdog.start()
try:
    connection = None
    for attempt in range(3):  # another program may take the free port before the server does
        server, port = start()
        deadline = time.time() + 60
        while connection is None and server.poll() is None and time.time() < deadline:
            connection = simple.Connect("localhost", port, timeout=5)
        if connection is not None:
            break
        print("no connection to the server on port %d (attempt %d, server status %s)"
              % (port, attempt + 1, server.poll()), flush=True)
        stop(server)
        server = None
    if connection is None:
        raise RuntimeError("pvserver did not start, or the client could not connect")
    served = connection.GetNumberOfDataPartitions()
    print("connected to localhost:%d, %d server ranks" % (port, served), flush=True)
    lbo_mpi_session.load(plugin)
    status = lbo_mpi_session.run(served, work)
    if served != ranks:
        print("FAILED: the server has %d ranks, not %d" % (served, ranks))
        status = 1
    simple.Disconnect()
finally:
    watchdog.cancel()
    if server is not None:
        try:
            server.wait(5)  # it may end by itself once its client has gone
        except subprocess.TimeoutExpired:
            pass
        stop(server)
        print("server ended (status %s)" % server.returncode, flush=True)
sys.exit(status)
