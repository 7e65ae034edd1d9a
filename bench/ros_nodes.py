"""ROS node helpers shared by the stack benchmarks (fuzz, soak)."""

from __future__ import annotations


def node_pids(nodes: list[str], caller: str) -> dict[str, int | None]:
    """Each node's process id as its XML-RPC API reports it; None for a node that is gone.
    A node that died and was respawned answers with another pid: compare pids, not pings."""
    import xmlrpc.client

    import rosgraph
    import rosnode

    master = rosgraph.Master(caller)
    pids: dict[str, int | None] = {}
    for name in nodes:
        try:
            api = rosnode.get_api_uri(master, name, skip_cache=True)
            if api is None:
                pids[name] = None
                continue
            code, _, pid = xmlrpc.client.ServerProxy(api).getPid(caller)
            pids[name] = int(pid) if code == 1 else None
        except (OSError, xmlrpc.client.Error, rosgraph.MasterException):
            pids[name] = None
    return pids
