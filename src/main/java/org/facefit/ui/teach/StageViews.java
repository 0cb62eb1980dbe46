package org.facefit.ui.teach;

import java.util.EnumMap;
import java.util.Map;

import org.facefit.teach.Stage;

/** Which {@link StageView} draws which {@link Stage}: one view per stage, one line each. */
final class StageViews {
    private static final Map<Stage, StageView> VIEWS = new EnumMap<>(Stage.class);

    static {
        VIEWS.put(Stage.FEATURES, new FeaturesView());
        VIEWS.put(Stage.CONTOURS, new ContoursView());
        VIEWS.put(Stage.FLATTENED, new FlattenedView());
        VIEWS.put(Stage.WEIGHTS, new WeightsView());
        VIEWS.put(Stage.TRANSFER, new TransferView());
        VIEWS.put(Stage.UVS, new UvsView());
        VIEWS.put(Stage.TEXTURED, new TexturedView());
        VIEWS.put(Stage.TEMPLATE, new TemplateView());
        VIEWS.put(Stage.REMAP, new RemapView());
    }

    private StageViews() { }

    /** The view of a stage; every stage has one. */
    static StageView of(Stage stage) {
        StageView v = VIEWS.get(stage);
        if (v == null) throw new IllegalArgumentException("no view for stage " + stage);
        return v;
    }
}
