# gt_instances.so: detections from the instance labels a scene carries.
gopla_add_plugin(gt_instances SOURCES plugin.cpp LIBS gopla::detector_common gopla::geometry)
