// What `inbetween render` asks of the export page, and how the page hands back its output.
// Shared by both sides (plain data, no DOM, no Node).

export type RenderFormat = 'mp4' | 'webm' | 'avi' | 'png';

export interface RenderJob {
  /** The scene as the editor writes it (toSceneJson), already validated by the command. */
  readonly sceneJson: string;
  readonly format: RenderFormat;
  readonly width: number;
  readonly height: number;
  readonly fps: number;
  /** Frames first … last (inclusive) of the whole sequence. */
  readonly first: number;
  readonly last: number;
  /** The id of the camera object the frames are seen through (`--camera`); the home view when left out. */
  readonly camera?: string;
}

/** The page POSTs a video here once it is complete, and each PNG frame to FRAME_PATH + its number. */
export const VIDEO_PATH = '/out/video';
export const FRAME_PATH = '/out/frame/';

declare global {
  interface Window {
    /** Installed by the page; resolves once every output has been accepted by the command. */
    inbetweenRender?: (job: RenderJob) => Promise<void>;
    /** Installed by the command (playwright's exposeFunction): frames done and in the job. */
    inbetweenProgress?: (done: number, total: number) => Promise<void>;
  }
}
