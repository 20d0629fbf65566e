"""A multi-node Ray cluster on one machine, for tests and for trying the Ray backend.

:func:`local_cluster` starts a head and further nodes with ``ray.cluster_utils.Cluster``:
separate raylets and object stores, each node with a temporary folder of its own, as
``ray start --head`` and ``ray start --address`` on separate machines would give. The
cluster exists only inside the ``with`` block.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

MB = 1024 * 1024


@contextmanager
def local_cluster(nodes: int = 2, cpus_per_node: int = 1,
                  object_store_mb: int = 200) -> Iterator[tuple[Any, list[Path]]]:
    """A running cluster of ``nodes`` nodes and the nodes' temporary folders (head first)."""
    import ray
    from ray.cluster_utils import Cluster

    # Cluster writes the head's address into Ray's default folder (tempdir/ray) whatever
    # temp_dir the nodes get; on a machine where Ray never ran, that folder is missing.
    Path(tempfile.gettempdir(), "ray").mkdir(exist_ok=True)
    dirs = [Path(tempfile.mkdtemp(prefix=f"rn{i}", dir="/tmp")) for i in range(nodes)]
    args = {"num_cpus": cpus_per_node, "object_store_memory": object_store_mb * MB}
    cluster = Cluster(initialize_head=True,
                      head_node_args={**args, "include_dashboard": False,
                                      "temp_dir": str(dirs[0])})
    try:
        for d in dirs[1:]:
            cluster.add_node(**args, temp_dir=str(d))
        cluster.wait_for_nodes()
        yield cluster, dirs
    finally:
        if ray.is_initialized():
            ray.shutdown()
        cluster.shutdown()
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)
