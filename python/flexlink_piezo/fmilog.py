"""FMI 2.0 logger callbacks of one instance each, through fmpy's one message-formatting proxy.

fmi2CallbackLogger is variadic, which a ctypes callback cannot be, so fmpy's logging library
(`fmpy.logging.addLoggerProxy`) puts a C function in the callbacks struct that formats the
message and passes it on to the Python callback the struct held. That library keeps the
Python callback in one process-wide variable: every call of `addLoggerProxy` redirects every
struct proxied before, fmpy's own default callbacks (what `FMU2Slave.instantiate()` uses)
included. A callback made per instance and registered there dangles once that instance is
collected, and the next message of any instance in the process — an fmi2Error refused by an
FMU instantiated with fmpy's defaults, say — calls freed memory (a segmentation fault, or a
message silently lost if the memory is not reused yet).

So the proxy is registered once, here, with one callback that lives as long as the process
and routes each message by the componentEnvironment the struct carries: to the function
`callbacks(log)` registered for it, or, for fmpy's defaults (environment NULL), to fmpy's own
printer, as before. Nothing else in the process should call `addLoggerProxy`.
"""

from __future__ import annotations

import itertools
import weakref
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

#: The logger of each live struct, by the componentEnvironment it carries.
_LOGGERS: dict[int, Log] = {}
_NEXT = itertools.count(1)


def _route(env, instance, status, category, message):
    log = _LOGGERS.get(env or 0)
    if log is None:
        printLogMessage(env, instance, status, category, message)
    else:
        log(env, instance, status, category, message)


# Module globals: the one callback the proxy calls must outlive every instance.
_ROUTE = fmi2CallbackLoggerTYPE(_route)
_PROXIED = fmi2CallbackFunctions()
_PROXIED.logger = _ROUTE
addLoggerProxy(byref(_PROXIED))


class Callbacks(fmi2CallbackFunctions):
    """An fmi2CallbackFunctions for one instance (a Python subclass, so it can be watched by
    a weak reference: its logger is unregistered when it is collected)."""


def callbacks(log: Log) -> Callbacks:
    """Callbacks whose logger hands `log` each message formatted (as C masters print it).

    Keep the result until fmi2FreeInstance; fmpy's calloc and free allocate.
    """
    key = next(_NEXT)
    c = Callbacks()
    c.logger = _PROXIED.logger  # the proxy's C function, which calls _route
    c.allocateMemory = defaultCallbacks.allocateMemory
    c.freeMemory = defaultCallbacks.freeMemory
    c.componentEnvironment = key
    _LOGGERS[key] = log
    weakref.finalize(c, _LOGGERS.pop, key, None)
    return c
