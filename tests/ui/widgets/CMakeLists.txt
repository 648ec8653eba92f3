# SPDX-License-Identifier: MIT
# tests/ui/widgets — one QtTest per widget, on the offscreen platform.
include(HsmcTesting)
hsmc_add_test(plantview SOURCES tst_plantview.cpp LIBS hsmc_widgets GUI LABELS widgets)
hsmc_add_test(fuzzyeditor SOURCES tst_fuzzyeditor.cpp LIBS hsmc_widgets GUI LABELS widgets)
hsmc_add_test(helpbrowser SOURCES tst_helpbrowser.cpp LIBS hsmc_widgets GUI LABELS widgets)
hsmc_add_test(fuzzyfileactions SOURCES tst_fuzzyfileactions.cpp LIBS hsmc_widgets GUI LABELS widgets)
hsmc_add_test(tooltips SOURCES tst_tooltips.cpp LIBS hsmc_widgets GUI LABELS widgets)
hsmc_add_test(plantviewany SOURCES tst_plantviewany.cpp TestChainPlant.h LIBS hsmc_widgets GUI LABELS widgets)
