"""FMI 2.0 logger callbacks of one instance each, independent of fmpy's message proxy.

fmi2CallbackLogger is variadic, which a ctypes callback cannot be, so fmpy's logging library
(`fmpy.logging.addLoggerProxy`) puts a C function in the callbacks struct that formats the
message and passes it on to the Python callback the struct held. That library keeps the
Python callback in one process-wide variable: every call of `addLoggerProxy` redirects every
struct proxied before, fmpy's own default callbacks (what `FMU2Slave.instantiate()` uses)
included. A callback made per instance and registered there (as `fmpy.simulate_fmu` does
with its `logger` argument) dangles once it is collected, and the next message of any
proxied instance in the process — an fmi2Error refused by an FMU instantiated with fmpy's
defaults, say — calls freed memory: a segmentation fault, or a message silently lost if the
memory is not reused yet.

So `callbacks` does not use the proxy: its logger is a ctypes callback of the five fixed
arguments, kept alive by the struct. That is exact for this project's FMUs, whose glue
passes every message as a format string with no conversion (each `%` doubled) and no
variadic argument; the doubling is undone here. `repoint_fmpy_proxy` puts fmpy's proxy
back on a printer that lives as long as the process, after fmpy code that redirected it.
"""

from __future__ import annotations

from ctypes import byref
from typing import Callable

from fmpy.fmi2 import (
    defaultCallbacks,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    printLogMessage,
)
from fmpy.logging import addLoggerProxy

#: A logger: (environment, instance name, status, category, message), the strings as bytes.
Log = Callable[[int | None, bytes | None, int, bytes | None, bytes | None], None]


def callbacks(log: Log) -> fmi2CallbackFunctions:
    """Callbacks whose logger hands `log` each message of one of this project's FMUs.

    Keep the result until fmi2FreeInstance (it keeps the ctypes callback alive); fmpy's
    calloc and free allocate.
    """

    def unescape(env, instance, status, category, message):
        # The glue's format strings print as themselves with `%%` read as `%`.
        text = message.replace(b"%%", b"%") if message else message
        log(env, instance, status, category, text)

    c = fmi2CallbackFunctions()
    c.logger = fmi2CallbackLoggerTYPE(unescape)
    c.allocateMemory = defaultCallbacks.allocateMemory
    c.freeMemory = defaultCallbacks.freeMemory
    return c


# A module global: the printer the proxy is pointed back at must outlive every instance.
_PRINT = fmi2CallbackLoggerTYPE(printLogMessage)


def repoint_fmpy_proxy() -> None:
    """Points fmpy's process-wide message proxy back at fmpy's printer (what instances made
    with fmpy's default callbacks log through), e.g. after `fmpy.simulate_fmu(logger=…)`
    left it on that call's callback, which is freed once the call returns."""
    target = fmi2CallbackFunctions()
    target.logger = _PRINT
    addLoggerProxy(byref(target))
