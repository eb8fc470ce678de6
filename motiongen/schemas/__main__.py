from motiongen.schemas import write_all

write_all()
print("wrote motiongen/schemas/job.schema.json, manifest.schema.json and rig_map.schema.json")
