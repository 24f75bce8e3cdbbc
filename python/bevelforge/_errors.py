"""The error bevelforge raises for bad input."""

from __future__ import annotations

from typing import Any, Dict, Tuple


class InputError(ValueError):
    """Bad input: the same refusal the command line gives with exit code 2.

    Attributes:
        key: the parameter (``"pair.module"``, ``"pinion.bore"``) or keyword
            (``"tolerance"``) at fault; empty when the refusal concerns the
            pair as a whole (an undercut, a pointed tooth).
        value: the value as given, with its unit; empty when not applicable.
        allowed: what is allowed instead; empty when not applicable.
        message: the whole message, word for word what the CLI prints.
    """

    def __init__(self, key: str, value: str, allowed: str, message: str) -> None:
        super().__init__(message)
        self.key = key
        self.value = value
        self.allowed = allowed
        self.message = message

    def __reduce__(self) -> Tuple[Any, ...]:  # picklable, for multiprocessing users
        return (type(self), (self.key, self.value, self.allowed, self.message))


class SimulationStopped(InputError):
    """A simulation the integrator could not finish with the settings given
    (the CLI's exit code 2 after writing the partial files).

    Attributes:
        result: what was computed up to the stop, as ``Pair.simulate``
            returns it, with ``"complete": False`` and the stop's time, reason
            and state.
    """

    def __init__(self, message: str, result: Dict[str, Any]) -> None:
        super().__init__("simulation", "", "settings the integrator can follow", message)
        self.result = result

    def __reduce__(self) -> Tuple[Any, ...]:
        return (type(self), (self.message, self.result))
