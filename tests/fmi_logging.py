"""fmpy callbacks that collect an FMU's log messages, shared by the FMI tests."""
import ctypes

from fmpy import calloc, free
from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy


def collecting_callbacks(messages):
    """Callbacks whose logger appends (status, category, message) to `messages`; fmpy's proxy
    formats the printf-style varargs. Keep the returned object alive as long as the instance."""

    def log(_env, _name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks
