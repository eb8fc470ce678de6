from motiongen.schemas import SCHEMA_FILES, write_all

write_all()
print("wrote " + ", ".join(f"motiongen/schemas/{name}" for name in SCHEMA_FILES.values()))
