"""fmpy callbacks that collect an FMU's log messages, shared by the FMI tests."""
import ctypes

from fmpy import calloc, free
from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy

# fmpy's native logger proxy keeps a global pointer to the last Python logger it wrapped; a later
# FMU instance can still call it after the test that made it is gone. Keeping every callbacks
# object alive for the whole session stops that call from landing in freed memory (it crashed
# test_allocators.py whenever an FMI test with a collecting logger ran before it).
_KEEP_ALIVE = []


def collecting_callbacks(messages):
    """Callbacks whose logger appends (status, category, message) to `messages`; fmpy's proxy
    formats the printf-style varargs."""

    def log(_env, _name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(callbacks))
    _KEEP_ALIVE.append(callbacks)
    return callbacks


def collecting_log_message(messages):
    """An FMI 3.0 logMessage (for FMU3Slave.instantiate(logMessage=...)) that appends
    (status, category, message) to `messages`. FMI 3.0's logMessage is not variadic, so no
    native proxy is involved; the callable is still kept alive for the session, like the
    FMI 2.0 callbacks above."""

    def log(_env, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    _KEEP_ALIVE.append(log)
    return log
