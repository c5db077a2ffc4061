package dev.kitsuke.ui;

import dev.kitsuke.export.ExportTarget;
import dev.kitsuke.export.GarmentSurface;
import dev.kitsuke.export.GltfExporter;
import dev.kitsuke.export.ImageSize;
import dev.kitsuke.export.ObjExporter;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.io.SvgPatternWriter;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.PngCapture;
import dev.kitsuke.ui.view3d.View3DPanel;
import java.awt.Component;
import java.awt.event.ActionEvent;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.ExecutionException;
import java.util.function.Supplier;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JOptionPane;
import javax.swing.SwingWorker;
import javax.swing.event.MenuEvent;
import javax.swing.event.MenuListener;
import javax.swing.filechooser.FileNameExtensionFilter;

/**
 * File &gt; Export: the garment as OBJ + MTL, body and garment as glTF binary, the 3D view as a PNG of a
 * chosen size (drawn again offscreen at that size, from the view's camera), the pattern as SVG. The scene is
 * copied on the event thread and written in the background; each file is written atomically, and a
 * failure is one line in the status bar and a dialog.
 */
final class ExportActions {
    /** Writes one export's files (worker thread). */
    @FunctionalInterface
    private interface Job {
        String run() throws IOException;
    }

    private final Component owner;
    private final DressingPane dressing;
    private final Supplier<Pattern> pattern;
    private final StatusBar status;
    private File directory;

    /**
     * @param owner    the window, for dialogs
     * @param dressing the left pane: its body, garment and 3D view
     * @param pattern  the editor's pattern now
     * @param status   the window's status bar
     */
    ExportActions(Component owner, DressingPane dressing, Supplier<Pattern> pattern, StatusBar status) {
        this.owner = owner;
        this.dressing = dressing;
        this.pattern = pattern;
        this.status = status;
    }

    /** @return the Export submenu; the garment OBJ is enabled while there is a garment */
    JMenu menu() {
        JMenu m = new JMenu("Export");
        String objTip = "The garment as Wavefront OBJ + MTL; texture coordinates are the pattern's, in metres";
        Action obj = action("Garment OBJ\u2026", objTip, () -> {
            if (exportable(true)) choose("Export garment OBJ", "Wavefront OBJ (*.obj)", ".obj", "garment.obj", this::exportObj);
        });
        m.add(obj);
        m.add(action("glTF (.glb)\u2026", "Body and garment as one glTF 2.0 binary file, metres (the body alone before a wrap)", () -> {
            if (exportable(false)) choose("Export glTF", "glTF binary (*.glb)", ".glb", "kitsuke.glb", this::exportGlb);
        }));
        m.addMenuListener(new MenuListener() {
            @Override
            public void menuSelected(MenuEvent e) {
                boolean has = dressing.scene().garment() != null;
                obj.setEnabled(has);
                obj.putValue(Action.SHORT_DESCRIPTION, has ? objTip : "No garment to export yet: Wrap first (Ctrl+Enter)");
            }

            @Override
            public void menuDeselected(MenuEvent e) {
                // nothing to update
            }

            @Override
            public void menuCanceled(MenuEvent e) {
                // nothing to update
            }
        });
        m.add(action("3D view PNG\u2026", "The 3D view drawn again at the size you choose",
                () -> {
                    ImageSize size = askSize();
                    if (size != null) choose("Export 3D view PNG", "PNG image (*.png)", ".png", "kitsuke-view.png", f -> exportPng(f, size));
                }));
        m.add(action("Pattern SVG\u2026", "The pattern as SVG in millimetres, laid out as in the editor",
                () -> choose("Export pattern SVG", "SVG (*.svg)", ".svg", "pattern.svg", this::exportSvg)));
        return m;
    }

    /**
     * Says before the file dialog why the garment cannot be exported (none yet, or a refined cloth whose
     * triangles' pieces an older project did not keep).
     *
     * @param needsGarment whether the export is of the garment (else the body may go alone)
     * @return whether to ask for the file
     */
    private boolean exportable(boolean needsGarment) {
        try {
            if (garment() != null || !needsGarment) return true;
            refuse("No garment to export yet: Wrap first");
        } catch (BadInputException e) {
            refuse(e.getMessage());
        }
        return false;
    }

    private void choose(String title, String filter, String ext, String suggested, java.util.function.Function<Path, SwingWorker<String, Void>> export) {
        JFileChooser chooser = new JFileChooser(directory);
        chooser.setDialogTitle(title);
        chooser.setFileFilter(new FileNameExtensionFilter(filter, ext.substring(1)));
        chooser.setSelectedFile(new File(suggested));
        if (chooser.showSaveDialog(owner) != JFileChooser.APPROVE_OPTION) return;
        directory = chooser.getCurrentDirectory();
        export.apply(ExportTarget.withExtension(chooser.getSelectedFile().toPath(), ext));
    }

    /** Asks for a picture size, the view's own by default; null when cancelled or refused. */
    private ImageSize askSize() {
        View3DPanel view = dressing.view();
        String answer = (String) JOptionPane.showInputDialog(owner, "Picture size in pixels (width x height):", "Export 3D view PNG",
                JOptionPane.QUESTION_MESSAGE, null, null, Math.max(ImageSize.MIN, view.getWidth()) + "x" + Math.max(ImageSize.MIN, view.getHeight()));
        if (answer == null) return null;
        try {
            return ImageSize.parse(answer, "size");
        } catch (BadInputException e) {
            failed(e.getMessage());
            return null;
        }
    }

    /**
     * Writes the garment as OBJ (metres) with its MTL beside it.
     *
     * @param file the OBJ
     * @return the running export, or null when there is no garment or it cannot be exported (said in the
     *         status bar)
     */
    SwingWorker<String, Void> exportObj(Path file) {
        GarmentSurface g;
        try {
            g = garment();
        } catch (BadInputException e) {
            return refuse(e.getMessage());
        }
        if (g == null) return refuse("No garment to export yet: Wrap first");
        return start(file, () -> {
            Path mtl = ObjExporter.write(g, file, LengthUnit.M);
            return "Exported " + file + " and " + mtl.getFileName() + " (" + g.vertexCount() + " vertices)";
        });
    }

    /**
     * Writes body and garment (the body alone before a wrap) as glTF binary.
     *
     * @param file the {@code .glb}
     * @return the running export, or null when the garment cannot be exported (said in the status bar)
     */
    SwingWorker<String, Void> exportGlb(Path file) {
        TriMesh body = dressing.scene().body().mesh();
        GarmentSurface g;
        try {
            g = garment();
        } catch (BadInputException e) {
            return refuse(e.getMessage());
        }
        return start(file, () -> {
            GltfExporter.write(body, g, file);
            return "Exported " + file + (g == null ? " (body only: no garment yet)" : " (body and garment)");
        });
    }

    /**
     * Draws the 3D view again at a size and writes it as PNG.
     *
     * @param file the PNG
     * @param size its size
     * @return the running export, or null without a 3D view
     */
    SwingWorker<String, Void> exportPng(Path file, ImageSize size) {
        View3DPanel view = dressing.view();
        if (view.renderer() == null) return refuse("No 3D view to export (" + view.unavailableReason() + ")");
        Camera camera = new Camera().set(view.camera());
        return start(file, () -> {
            PngCapture.write(view.renderer().renderImage(camera, size.width(), size.height()), file);
            return "Exported " + file + " (" + size + ")";
        });
    }

    /**
     * Writes the editor's pattern as SVG.
     *
     * @param file the SVG
     * @return the running export
     */
    SwingWorker<String, Void> exportSvg(Path file) {
        Pattern p = pattern.get();
        return start(file, () -> {
            SvgPatternWriter.write(p, file);
            return "Exported " + file + " (" + p.pieces().size() + " pieces)";
        });
    }

    /** The garment as it is now (a copy), or null without one (BadInputException where it cannot be exported). */
    private GarmentSurface garment() {
        Garment g = dressing.scene().garment();
        return g == null ? null : GarmentSurface.of(g.tri(), g.positions(), g.result().triPiece(), g.result().cornerUv(), g.pattern());
    }

    private SwingWorker<String, Void> start(Path file, Job job) {
        SwingWorker<String, Void> w = new SwingWorker<>() {
            @Override
            protected String doInBackground() throws IOException {
                return job.run();
            }

            @Override
            protected void done() {
                try {
                    status.show(get());
                } catch (ExecutionException e) {
                    failed(FailureLines.writing(file, e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        w.execute();
        return w;
    }

    private SwingWorker<String, Void> refuse(String line) {
        status.error(line);
        return null;
    }

    private void failed(String line) {
        status.error(line);
        JOptionPane.showMessageDialog(owner, line, "Cannot export", JOptionPane.ERROR_MESSAGE);
    }

    private static Action action(String name, String tip, Runnable run) {
        Action a = new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                run.run();
            }
        };
        a.putValue(Action.SHORT_DESCRIPTION, tip);
        return a;
    }
}
