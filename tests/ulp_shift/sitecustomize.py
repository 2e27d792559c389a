"""Stand in, inside notebook kernels, for a machine whose numpy rounds differently.

numpy chooses its float64 ``exp``, ``log``, ``power``... kernels by CPU at run
time, and the SIMD ones (AVX-512, SVML) are not correctly rounded: another
machine's results can differ from this one's by a few ulp.  With this folder
on ``PYTHONPATH`` (``tests/conftest.py`` puts it there for the test run),
every Jupyter kernel (a process started by jupyter_client, which sets
``JPY_PARENT_PID``) shifts the results of those functions by -2 to +2 ulp, as
called from the package's Python modules, so nbval compares the committed
notebooks with a run that took other last bits.  Modules holding numba
functions are left alone: numba compiles against numpy itself, and its
kernels call the C library's functions, not numpy's dispatched ones.
"""
import os
import sys

if "JPY_PARENT_PID" in os.environ:
    import importlib.abc
    import types

    #: numpy functions whose float64 kernels are dispatched by CPU (exp/log/power and SVML's).
    SHIFTED = ("exp", "exp2", "expm1", "log", "log2", "log10", "log1p", "power", "sin", "cos", "tan",
               "arcsin", "arccos", "arctan", "arctan2", "sinh", "cosh", "tanh", "cbrt")

    def _shifted(function):
        import numpy as np

        def shifted(*args, **kwargs):
            result = function(*args, **kwargs)
            values = np.asarray(result)
            if values.dtype != np.float64:
                return result
            # -2..+2 ulp, chosen from the value's own bits: the same input always moves the same way
            steps = (values.view(np.int64) >> 7) % 5 - 2
            moved = np.where(np.isfinite(values), values + steps * np.spacing(values), values)
            return moved if isinstance(result, np.ndarray) else np.float64(moved)

        return shifted

    class _ShiftedNumpy(types.ModuleType):
        """numpy, with :data:`SHIFTED` functions moved by a few ulp."""

        def __init__(self):
            import numpy

            super().__init__("numpy")
            self.__dict__.update({name: _shifted(getattr(numpy, name)) for name in SHIFTED})
            self._numpy = numpy

        def __getattr__(self, name):
            return getattr(self._numpy, name)

    def _holds_numba_functions(module):
        dispatcher = sys.modules.get("numba.core.dispatcher")
        return dispatcher is not None and any(isinstance(value, dispatcher.Dispatcher)
                                              for value in vars(module).values())

    class _ShiftAfterImport(importlib.abc.MetaPathFinder):
        """Gives each ``clutchstudy`` module that uses ``np`` and holds no numba function the shifted numpy."""

        def find_spec(self, name, path, target=None):
            if not name.startswith("clutchstudy"):
                return None
            for finder in sys.meta_path:
                if finder is self:
                    continue
                spec = getattr(finder, "find_spec", lambda *a: None)(name, path, target)
                if spec is not None:
                    break
            else:
                return None
            loader = spec.loader
            execute = loader.exec_module

            def exec_module(module):
                execute(module)
                if getattr(module, "np", None) is sys.modules.get("numpy") and not _holds_numba_functions(module):
                    module.np = _ShiftedNumpy()

            loader.exec_module = exec_module
            return spec

    sys.meta_path.insert(0, _ShiftAfterImport())
