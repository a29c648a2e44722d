"""The live 3D view of the simulation in a browser (the stand-in's gzweb): an HTTP server inside
the simulation server (view.py) that serves the page, its bundle and the package's meshes
(site.py), and streams the models' states as server-sent events (messages.py)."""
