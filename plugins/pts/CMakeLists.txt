mrc_add_plugin(mrc_format_pts pts_format.cpp pts_plugin.cpp)
