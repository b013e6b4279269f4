# An OctoMap octree, field for field octomap_msgs/Octomap: octomap_msgs' conversions
# (binaryMsgToMap, msgToMap) and octomap tools read the same bytes.
Header header      # frame of the tree (odom), stamp of the latest frame inserted
bool binary        # true: data holds OcTree::writeBinaryData (maximum likelihood, 2 bits per node)
string id          # class of the tree: "OcTree"
float64 resolution # m, voxel edge at the finest level
int8[] data        # the serialised tree
