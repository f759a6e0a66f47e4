"""Interactive widgets of the course (ipywidgets, pythreejs, ipympl).

One module per widget; each widget class exposes its state as plain
attributes and every UI event goes through a public method, so tests drive
the same code path a mouse or slider does.  Algorithm modules never import
this package.
"""
