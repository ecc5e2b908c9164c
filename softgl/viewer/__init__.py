"""``softgl view``: a local web page that shows a scene rendered by softgl, with the mouse
orbiting, panning and zooming the camera and panels for the course's parameters
(:mod:`.session`), served by a small HTTP server bound to 127.0.0.1 (:mod:`.server`)."""
