# The MDAnalysis call that loads a rodflow trajectory, as docs/trajectory-schema.md documents it:
# the first ```python block after the marker line "<!-- tested by tests/schema/mdanalysis_call.py
# -->" in that file, run as written with its file name "traj.h5" replaced. Shared by the scripts
# of tests/schema/test_h5md_readers.cpp, so that the tests run the documented text itself.
import pathlib

MARKER = "<!-- tested by tests/schema/mdanalysis_call.py -->"


def documented_call(doc):
    text = pathlib.Path(doc).read_text()
    after = text[text.index(MARKER) + len(MARKER):]
    start = after.index("```python\n") + len("```python\n")
    return after[start:after.index("```", start)]


def load(doc, trajectory):
    """Runs the documented call on trajectory; returns the Universe it makes (`u`)."""
    code = documented_call(doc).replace('"traj.h5"', repr(str(trajectory)))
    scope = {}
    exec(compile(code, doc, "exec"), scope)
    return scope["u"]
