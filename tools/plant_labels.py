"""A short, unique, readable label for each plant of a results folder, for the tools.

summary.json's "plants" are one entry per model file ("model": its path), and their "name"
is the plant type, which two generic models (method §13: arm6.xml, spatial_arm3.xml, both
"rigid") share. The label is the model file's stem (the type's name for the shipped fixed
plants: coupled_vdp.xml is "coupled_vdp"), preceded by as many of its folders as tell two
models of one stem apart ("a-arm", "b-arm" for a/arm.xml, b/arm.xml), so that it can start
a file name.
"""
import os


def _components(model):
    """models/arm6.xml → ["models", "arm6"]: the path's parts, the file without its suffix."""
    head, tail = os.path.split(os.path.normpath(model))
    parts = [os.path.splitext(tail)[0]]
    while head and head != os.path.dirname(head):
        head, tail = os.path.split(head)
        parts.insert(0, tail)
    return [p for p in parts if p not in ("", ".")]


def model_labels(models):
    """{model path: label} for the given model paths (each once)."""
    models = list(dict.fromkeys(models))
    parts = {m: _components(m) or ["model"] for m in models}
    depth = dict.fromkeys(models, 1)

    def label(m):
        return "-".join(parts[m][-depth[m]:])

    while True:
        by_label = {}
        for m in models:
            by_label.setdefault(label(m), []).append(m)
        grew = False
        for same in by_label.values():
            if len(same) > 1:
                for m in same:
                    if depth[m] < len(parts[m]):
                        depth[m] += 1
                        grew = True
        if not grew:
            break
    # Only paths whose folders' names contain "-" can still share a label ("a-b/c.xml" and
    # "a/b-c.xml"): number the later ones.
    labels, used = {}, set()
    for m in models:
        text, k = label(m), 1
        while text in used:
            k += 1
            text = f"{label(m)}-{k}"
        used.add(text)
        labels[m] = text
    return labels


def plant_text(plant, label):
    """How a caption names a plant: its type, and its label when that differs ("rigid:
    arm6")."""
    return plant["name"] if label == plant["name"] else f"{plant['name']}: {label}"
