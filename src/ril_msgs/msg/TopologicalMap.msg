# The topological route map: places and landmarks, no metric reference system.
Header header
TopologicalNode[] nodes
TopologicalEdge[] edges
