"""``rollplane explore``: an interactive damper explorer in the browser (docs/explore.md).

:func:`make_server` builds the Panel/Bokeh server (one session per browser tab, bound to the
loopback unless told otherwise), :func:`serve` runs it until interrupted. The page itself is
:mod:`.app`; the case, its validation, runs and sweeps :mod:`.case`; the rear-view poses
:mod:`.poses`; the export texts :mod:`.export`.
"""
from __future__ import annotations

import socket
import threading

DEFAULT_HOST = "127.0.0.1"


def _free_port(host):
    with socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET) as sock:
        sock.bind((host, 0))
        return sock.getsockname()[1]


def make_server(vehicle=None, source_text=None, *, host=DEFAULT_HOST, port=0, show=False,
                model_choice=False):
    """Build (not start) the explorer's server.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car.
    source_text : str, optional
        The vehicle's TOML text (exported with the page's dampers); default: the packaged
        default file of the vehicle's model (then ``vehicle`` must be that default vehicle).
    host : str
        Address to listen on; the loopback ``127.0.0.1`` by default. Another interface only when
        asked (``rollplane explore --host``).
    port : int
        TCP port; 0 picks a free one.
    show : bool
        Open the page in the default browser once the server runs.
    model_choice : bool
        Offer a choice on the page between the built-in half-car and full vehicle (for a
        built-in ``vehicle``; ``rollplane explore`` without ``--vehicle``).

    Returns
    -------
    server : bokeh.server.server.Server
        Call ``server.start()`` and ``server.io_loop.start()``; ``server.port`` is the port.
    context : rollplane.explore.app.AppContext
        Shared state; ``context.warm`` is set once the kernel is compiled (a warm-up thread
        starts here).
    """
    import panel as pn

    from ..vehicle import default_full_vehicle_text, default_vehicle_text, load_vehicle
    from .app import AppContext, create_app

    if vehicle is None:
        vehicle = load_vehicle()
    if source_text is None:
        source_text = (default_full_vehicle_text() if vehicle.model == "full"
                       else default_vehicle_text())
    context = AppContext(vehicle, source_text)
    contexts = [context]
    if model_choice:
        other = "half" if vehicle.model == "full" else "full"
        contexts.append(AppContext(load_vehicle(model=other), default_full_vehicle_text()
                                   if other == "full" else default_vehicle_text()))
        for item in contexts:
            item.alternatives = {c.vehicle.model: c for c in contexts}

    def warm_up():   # the page's model first: its page opens as soon as it is ready
        for item in contexts:
            item.warm_up()

    threading.Thread(target=warm_up, name="rp-warm-up", daemon=True).start()
    port = int(port) or _free_port(host)
    if host in ("0.0.0.0", "::", ""):
        # every interface, as asked: pages may come by any of the machine's names
        origins = [f"*:{port}"]
    else:
        origins = [f"{host}:{port}"] + ([f"localhost:{port}"] if host == DEFAULT_HOST else [])
    server = pn.serve({"/": lambda: create_app(context)}, address=host, port=port,
                      websocket_origin=origins, show=False, start=False,
                      title="rollplane explore", verbose=False)
    if show:
        url = f"http://{'[' + host + ']' if ':' in host else host}:{server.port}/"
        server.io_loop.add_callback(lambda: _open_browser(url))
    return server, context


def _open_browser(url):
    import webbrowser

    try:
        webbrowser.open(url)
    except Exception:  # no browser: the URL is printed anyway
        pass


def serve(vehicle=None, source_text=None, *, host=DEFAULT_HOST, port=0, show=True,
          announce=print, model_choice=False):
    """Run the explorer until interrupted (see :func:`make_server`); ``announce`` gets the URL."""
    server, _ = make_server(vehicle, source_text, host=host, port=port, show=show,
                            model_choice=model_choice)
    server.start()
    shown = f"[{host}]" if ":" in host else host
    announce(f"rollplane explore: serving http://{shown}:{server.port}/ (Ctrl-C stops)")
    try:
        server.io_loop.start()
    finally:
        server.stop()
