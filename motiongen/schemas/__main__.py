from motiongen.schemas import write_all

write_all()
print("wrote motiongen/schemas/job.schema.json and manifest.schema.json")
