"""What the pvbatch plugin tests share: load the plugin, record checks, read a filter's output."""
import sys

from paraview.simple import LoadPlugin

failures = []


def load(plugin, namespace):
    """Load the Landslide plugin into the caller's namespace (its filters become callables there)."""
    LoadPlugin(plugin, remote=False, ns=namespace)


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def output(proxy, port=0):
    """The filter's VTK output (pvbatch runs serial and built-in, so the object is local)."""
    return proxy.GetClientSideObject().GetOutputDataObject(port)


def field(proxy, name, port=0):
    array = output(proxy, port).GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array else float("nan")


def finish():
    print("%d failed" % len(failures))
    sys.exit(1 if failures else 0)
