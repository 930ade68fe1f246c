"""Registers py_leg_pid (leg_pid.py's law) when imported: the file that `stewartlab study
--python-law examples/python_law/py_leg_pid.py`, or a study's `python_laws`, loads."""
import leg_pid

leg_pid.register("py_leg_pid")
