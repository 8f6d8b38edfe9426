#pragma once
/// \file gui_main.h
/// The graphical application's entry point (called by app/main.cpp without a verb).

namespace accelcal::ui {

/// Runs the GUI. Options: --settings FILE (an ini file instead of the user's settings).
int guiMain(int argc, char **argv);

} // namespace accelcal::ui
