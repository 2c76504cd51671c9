"""The GUI panels of the 3D view: built once, handles kept; the view wires the callbacks."""

from dataclasses import dataclass

import viser

MODES = ("Goals", "Author graph")
HELP = {
    "Goals": "Click on the ground to add a goal: it snaps to the nearest node and the route "
             "is planned from the last goal (or the spawn). **Start mission** sends the robot.",
    "Author graph": "Click on the ground to add a node; click a node to select it (the last "
                    "two clicked are the selection). Drag the selected node with the gizmo. "
                    "Changes stay in a draft until **Save**.",
}


@dataclass
class Panels:
    mode: viser.GuiDropdownHandle
    help: viser.GuiMarkdownHandle
    site: viser.GuiMarkdownHandle
    # goals
    goals_folder: viser.GuiFolderHandle
    mission: viser.GuiMarkdownHandle
    start_mission: viser.GuiButtonHandle
    pause_mission: viser.GuiButtonHandle
    resume_mission: viser.GuiButtonHandle
    cancel_mission: viser.GuiButtonHandle
    new_mission: viser.GuiButtonHandle
    # authoring
    author_folder: viser.GuiFolderHandle
    selection: viser.GuiMarkdownHandle
    connect_one_way: viser.GuiButtonHandle
    connect_both: viser.GuiButtonHandle
    delete_node: viser.GuiButtonHandle
    delete_edges: viser.GuiButtonHandle
    speed_limit: viser.GuiNumberHandle
    cost: viser.GuiNumberHandle
    apply_edge: viser.GuiButtonHandle
    close_edges: viser.GuiButtonHandle
    reopen_edges: viser.GuiButtonHandle
    goal_name: viser.GuiTextHandle
    apply_name: viser.GuiButtonHandle
    save: viser.GuiButtonHandle
    discard: viser.GuiButtonHandle
    restore: viser.GuiButtonHandle
    problems: viser.GuiMarkdownHandle


def build_panels(server: viser.ViserServer) -> Panels:
    """The panels every browser shares (each browser's token and selection lines are its own,
    added by the view when it connects)."""
    gui = server.gui
    gui.configure_theme(control_width="large")
    mode = gui.add_dropdown("Mode", MODES, initial_value=MODES[0])
    help_text = gui.add_markdown(HELP[MODES[0]])
    site = gui.add_markdown("")

    goals_folder = gui.add_folder("Mission")
    with goals_folder:
        mission = gui.add_markdown("No mission yet.")
        start_mission = gui.add_button("Start mission", color="green", disabled=True,
                                       hint="Queue the goals clicked as a mission: the robot "
                                            "takes it when it is free.")
        pause_mission = gui.add_button("Pause", disabled=True,
                                       hint="Stop the robot where it is.")
        resume_mission = gui.add_button("Resume", disabled=True)
        cancel_mission = gui.add_button("Cancel mission", color="red", disabled=True)
        new_mission = gui.add_button("Clear goals", disabled=True,
                                     hint="Forget the goals clicked (not started yet).")

    author_folder = gui.add_folder("Graph authoring", visible=False)
    with author_folder:
        selection = gui.add_markdown("Nothing selected.")
        connect_one_way = gui.add_button("Connect one-way (1st -> 2nd)")
        connect_both = gui.add_button("Connect both ways")
        delete_node = gui.add_button("Delete selected node")
        delete_edges = gui.add_button("Delete edges between selected")
        speed_limit = gui.add_number("Speed limit", 1.0, min=0.05, max=1.0, step=0.05,
                                     hint="Fraction of full speed on the edges between the "
                                          "selected nodes.")
        cost = gui.add_number("Fixed cost", 0.0, min=0.0, max=1e6, step=0.1,
                              hint="0: cost from length and speed limit (Nav2 default); "
                                   "> 0: a fixed, non-overridable cost.")
        apply_edge = gui.add_button("Apply to edges between selected")
        close_edges = gui.add_button("Close edges between (run time)")
        reopen_edges = gui.add_button("Reopen edges between")
        goal_name = gui.add_text("Goal name", "", hint="Names the selected node as a goal; "
                                 "empty removes the name.")
        apply_name = gui.add_button("Set goal name")
        save = gui.add_button("Save", color="green")
        discard = gui.add_button("Discard draft")
        restore = gui.add_button("Restore previous version")
        problems = gui.add_markdown("")
    return Panels(mode, help_text, site, goals_folder, mission, start_mission, pause_mission,
                  resume_mission, cancel_mission, new_mission, author_folder, selection,
                  connect_one_way, connect_both, delete_node, delete_edges, speed_limit, cost,
                  apply_edge, close_edges, reopen_edges, goal_name, apply_name, save, discard,
                  restore, problems)
